"""Scratch folders for the Python tests, in the build tree, never in /tmp: BUILD is
the folder above the binaries' (the tests' first argument, build/bin), and a test
script tests/GROUP/NAME.py gets BUILD/test-scratch/GROUP/NAME/, emptied when the
script first asks for a folder and left there afterwards to look at (its pictures
and files); `make clean` removes it with the build."""
import os
import shutil
import sys

_made = []


def scratch_dir(bin_dir):
    """A new empty folder of this test script's own (1, 2, ... under its scratch root)."""
    script = os.path.abspath(sys.argv[0])
    group = os.path.basename(os.path.dirname(script))
    name = os.path.splitext(os.path.basename(script))[0]
    root = os.path.join(os.path.dirname(os.path.abspath(bin_dir)), "test-scratch", group, name)
    if not _made:
        shutil.rmtree(root, ignore_errors=True)
    _made.append(None)
    path = os.path.join(root, str(len(_made)))
    os.makedirs(path)
    return path
