"""Every subcommand takes --help (its usage on stdout, exit 0); an unknown option names
the nearest one the command takes; export and render print the path they wrote, one
line, and --quiet silences it."""
import os

from clitest import check, fails, run, tmpdir

COMMANDS = ("info", "export", "render", "inspect", "measure", "bench", "convert")
for command in COMMANDS:
    for flag in ("--help", "-h"):
        out, err = run(command, flag)
        check(out.startswith(f"usage: skinlab-cli {command}"), f"{command} {flag}: stdout {out!r}")
        check(err == "", f"{command} {flag}: stderr {err!r}")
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
print("ok")
