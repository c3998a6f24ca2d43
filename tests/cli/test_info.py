"""info --json reports the cylinder's counts and hierarchy."""
import json

from clitest import check, run

out, _ = run("info", "cylinder", "--json")
info = json.loads(out)
expected = {"vertices": 40 * 41, "triangles": 2 * 39 * 40, "joints": 3, "parents": [-1, 0, 1], "frames": 4,
            "max_influences": 2}
for key, value in expected.items():
    check(info[key] == value, f"{key}: {info[key]} != {value}")
check(len(info["joint_names"]) == 3 and info["fps"] > 0, "names or fps")
text, _ = run("info", "cylinder")
check("1640" in text and "joint1" in text, "plain info lacks counts or names")
print("ok")
