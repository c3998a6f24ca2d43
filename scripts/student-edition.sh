#!/usr/bin/env bash
# scripts/student-edition.sh OUT: writes the lab's student edition to OUT, a tree
# to hand out: the project without the teaching solution (lab/solution), in which
# the grader and the viewer work unchanged and `make test` passes (the tests that
# grade the solution say they are skipped, and why). It does not hide the answers
# (core/ and the grader's known mistakes stay readable); it only leaves the
# teaching solution out. docs/lab.md, "For teachers".
#
# From a git checkout: the files git knows (tracked, and new ones not ignored), as
# they are in the working tree. Otherwise: every file but .git and the build folders.
set -euo pipefail

if [[ $# -ne 1 || $1 == -h || $1 == --help ]]; then
  echo "usage: scripts/student-edition.sh OUT   (OUT: a folder that does not exist yet, or an empty one)" >&2
  exit 2
fi
out=$1
root=$(cd "$(dirname "$0")/.." && pwd -P)
if [[ -e $out && -n $(ls -A "$out" 2>/dev/null) ]]; then
  echo "student-edition: $out is not empty" >&2
  exit 2
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)

# The file list, NUL-separated, relative to the root; lab/solution left out. Git's
# only when the root is a checkout's top (not a tree inside another's build folder).
list_files() {
  if [[ $(git -C "$root" rev-parse --show-toplevel 2>/dev/null) == "$root" ]]; then
    git -C "$root" ls-files -z --cached --others --exclude-standard
  else
    (cd "$root" && find . \( -name .git -o -path ./build -o -path './build-*' \) -prune -o \( -type f -o -type l \) -print0 |
      sed -z 's|^\./||')
  fi
}
list_files | { grep -zv '^lab/solution/' || true; } | (cd "$root" && while IFS= read -r -d '' f; do
  # a file deleted from the working tree but still tracked is not copied
  [[ -e $f || -L $f ]] && printf '%s\0' "$f"
done) | (cd "$root" && tar --null --no-recursion -T - -cf -) | tar -xf - -C "$out"

if [[ ! -f $out/CMakeLists.txt || ! -f $out/lab/lab.hpp ]]; then
  echo "student-edition: no project found in $root" >&2
  exit 1
fi
if [[ -e $out/lab/solution ]]; then
  echo "student-edition: lab/solution got into $out" >&2
  exit 1
fi
count=$(find "$out" -type f | wc -l)
echo "student-edition: wrote $out ($count files), without lab/solution"
