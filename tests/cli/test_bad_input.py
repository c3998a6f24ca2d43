"""Bad input: one line on stderr naming what was wrong, exit 2, no output file."""
import os

from clitest import check, fails, tmpdir

d = tmpdir()
out = os.path.join(d, "x.obj")
cases = [
    (("export", "no-such-model", "--frame", "1", "--out", out), "no-such-model"),
    (("export", "cylinder", "--frame", "1", "--bogus", "--out", out), "--bogus"),
    (("export", "cylinder", "--frame", "4", "--out", out), "--frame"),
    (("export", "cylinder", "--frame", "-0.5", "--out", out), "--frame"),
    (("export", "cylinder", "--frame", "abc", "--out", out), "abc"),
    (("export", "cylinder", "--frame", "nan", "--out", out), "nan"),
    (("export", "cylinder", "--frame", "1", "--weights", "soft", "--out", out), "soft"),
    (("export", "cylinder", "--frame", "1", "--clip", "dance", "--out", out), "dance"),
    (("export", "cylinder", "--frame", "1"), "--out"),
    (("export", "cylinder", "--frame", "1", "--out", os.path.join(d, "missing", "x.obj")), "missing"),
    (("export", "cylinder", "--frame"), "--frame"),
    (("frobnicate",), "frobnicate"),
    (("info", "cylinder", "extra"), "extra"),
]
for args, named in cases:
    line = fails(*args)
    check(named in line, f"{args}: message {line!r} does not name {named!r}")
    check(not os.path.exists(out), f"{args}: left an output file")
check(os.listdir(d) == [], f"left files behind: {os.listdir(d)}")
print("ok")
