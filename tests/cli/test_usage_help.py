"""Every subcommand takes --help (its usage on stdout, exit 0), which explains every
option it takes, one a line, from the table its parser reads: each option listed is
accepted, with a value exactly when the help shows one, and options that only other
commands take are refused; an unknown option names the nearest one the command takes; every command that writes a file (export, render,
convert, measure --csv/--plot) refuses a name whose extension is not its format's
(exit 2, nothing written) and prints the path it wrote, one line, which --quiet
silences. export, render and measure share one rule for the pose: without --frame,
--time or --bind, frame 0 of the clip, as their usage says."""
import json
import os
import re

from clitest import check, fails, run, tmpdir

def json_value(text, key):
    return json.loads(text)[key]


COMMANDS = ("info", "export", "render", "inspect", "measure", "bench", "convert", "weights", "grade")
helps = {}
for command in COMMANDS:
    for flag in ("--help", "-h"):
        out, err = run(command, flag)
        check(out.startswith(f"usage: skinlab-cli {command}"), f"{command} {flag}: stdout {out!r}")
        check(err == "", f"{command} {flag}: stderr {err!r}")
    helps[command] = out
top, _ = run("--help")
check(re.findall(r"^  (\w+) ", top.split("\ncommands:\n", 1)[1], re.M) == list(COMMANDS),
      f"skinlab-cli --help lists {top!r}")


def explained(help_text):
    """{option: its placeholder, "" for a flag} from the help's lines "  --name VALUE  meaning"."""
    found = {}
    for m in re.finditer(r"^  (?:-h, )?(--[a-z-]+)(?: (\S+))?  ", help_text, re.M):
        found[m.group(1)] = m.group(2) or ""
    return found


def synopsis(help_text):
    """The options named in the usage line (the text up to the first blank line)."""
    return set(re.findall(r"(?<![\w-])(--[a-z-]+)", help_text.split("\n\n", 1)[0]))


everything = set()
for command, text in helps.items():
    options = explained(text)
    everything |= set(options)
    check("--help" in options, f"{command} --help has no line for --help")
    listed = synopsis(text)
    check(listed == set(options) - {"--help"},
          f"{command}: the usage line and the help's lines differ: {sorted(listed ^ (set(options) - {'--help'}))}")
# Each option the help lists is one the parser takes: all of them on one command line get
# past the parser (the command then fails on the model that is not there, or on a value).
missing_model = os.path.join(tmpdir(), "no-such-model")
valued = set()
for command, text in helps.items():
    options = explained(text)
    line = [command, missing_model if command != "bench" else "no-such-benchmark"]
    for name, value in options.items():
        if name != "--help":
            line += [name] + (["1"] if value else [])
    err = fails(*line)
    check("unknown option" not in err and "takes no value" not in err and "needs a value" not in err,
          f"{command} refused an option its help lists: {err!r}")
    # A value is taken exactly where the help shows one (each option once, by its first command).
    for name, value in options.items():
        if name == "--help" or name in valued:
            continue
        valued.add(name)
        err = fails(command, f"{name}=1") if not value else fails(command, name)
        wanted = "takes no value" if not value else "needs a value"
        check(wanted in err, f"{command} {name}: {err!r}, expected '{wanted}'")
    # The options only other commands take are refused.
    for name in sorted(everything - set(options)):
        check("unknown option " + name in fails(command, name, "1"), f"{command} took {name}, which its help omits")
# --help wins over anything else on the line, even a bad option.
out, _ = run("render", "cylinder", "--bogus", "--help")
check(out.startswith("usage: skinlab-cli render"), f"render ... --help: {out!r}")

# The nearest option of the command's own table, by edit distance.
slips = [
    (("render", "--shw", "mesh"), "did you mean --show?"),
    (("render", "--fram", "1"), "did you mean --frame?"),
    (("export", "--otu", "x.obj"), "did you mean --out?"),
    (("render", "--veiw", "top"), "did you mean --view?"),
    (("info", "--jsno"), "did you mean --json?"),
]
for args, hint in slips:
    line = fails(*args)
    check("unknown option " + args[1] in line and hint in line, f"{args}: {line!r}")
# Nothing near: no guess.
line = fails("render", "--frobnicate-everything")
check("did you mean" not in line, f"a far option got a guess: {line!r}")
# An option of another command is not offered: info takes no --out.
line = fails("info", "--ot", "x")
check("--out" not in line, f"info offered an option it does not take: {line!r}")

d = tmpdir()
obj = os.path.join(d, "bent.obj")
out, _ = run("export", "cylinder", "--frame", "2", "--out", obj)
check(out == obj + "\n", f"export printed {out!r}, expected the path it wrote")
out, _ = run("export", "cylinder", "--frame", "2", "--quiet", "--out", obj)
check(out == "", f"export --quiet printed {out!r}")

# A name that does not match the format: one line naming it and the extension wanted.
for args, name, wanted in (
        (("export", "cylinder", "--frame", "2", "--out"), "bent.png", ".obj"),
        (("render", "cylinder", "--out"), "bent.obj", ".png, .jpg or .jpeg"),
        (("convert", "cylinder", "--out"), "bent.obj", ".glb or .gltf"),
        (("measure", "cylinder", "--clip", "bend", "--method", "lbs", "--over-clip", "--plot"), "bent.jpg", ".png"),
        (("measure", "cylinder", "--clip", "bend", "--method", "lbs", "--over-clip", "--csv"), "bent.txt", ".csv")):
    path = os.path.join(d, "refused", name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    line = fails(*args, path)
    check(path in line and wanted in line, f"{args[0]} {name}: {line!r}")
    check(not os.path.exists(path), f"{args[0]} wrote the refused {name}")

# The paths written, in the order of the options' outputs; --quiet keeps the summary only.
csv, png = os.path.join(d, "bend.csv"), os.path.join(d, "bend.png")
measure = ("measure", "cylinder", "--clip", "bend", "--method", "lbs,dqs", "--over-clip", "--csv", csv, "--plot", png)
out, _ = run(*measure)
check(out.splitlines()[-2:] == [csv, png], f"measure printed {out.splitlines()[-3:]!r}, expected the two paths")
quiet, _ = run(*measure, "--quiet")
check(csv not in quiet and png not in quiet and "edge_change" in quiet, f"measure --quiet: {quiet!r}")
glb = os.path.join(d, "c.glb")
check(run("convert", "cylinder", "--out", glb)[0] == glb + "\n", "convert prints the path it wrote")
check(run("convert", "cylinder", "--out", glb, "--quiet")[0] == "", "convert --quiet prints nothing")

# One rule for the pose: frame 0 unless --frame, --time or --bind says otherwise.
for command in ("export", "render", "measure"):
    usage = run(command, "--help")[0]
    check("[--frame F (default 0)|--time T" in usage, f"{command}'s usage does not say frame 0 is the default: {usage!r}")
default, first = os.path.join(d, "default.obj"), os.path.join(d, "first.obj")
run("export", "cylinder", "--clip", "bend", "--out", default)
run("export", "cylinder", "--clip", "bend", "--frame", "0", "--out", first)
with open(default) as a, open(first) as b:
    check(a.read().splitlines()[1:] == b.read().splitlines()[1:], "export without --frame is not frame 0")
pictures = []
for extra in ((), ("--frame", "0"), ("--frame", "3")):
    path = os.path.join(d, f"render{len(pictures)}.png")
    run("render", "cylinder", "--clip", "bend", "--size", "64x48", *extra, "--out", path)
    with open(path, "rb") as f:
        pictures.append(f.read())
check(pictures[0] == pictures[1] != pictures[2], "render without --frame is not frame 0")
measured = [run("measure", "cylinder", "--clip", "bend", "--method", "lbs", *extra, "--json")[0]
            for extra in ((), ("--frame", "0"), ("--time", "0"), ("--time", "3"))]
check(measured[0] == measured[1], "measure without --frame is not frame 0")
check(json_value(measured[2], "edge_change") == json_value(measured[0], "edge_change")
      and json_value(measured[3], "edge_change") > 0.1, f"measure --time: {measured}")
print("ok")
