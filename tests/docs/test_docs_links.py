"""The documentation's references resolve: README.md and docs/*.md, and the code's
comments that cite them. Fails, listing each, on
- a relative link or image ([text](target), ![alt](target)) whose file does not
  exist, or whose #anchor is no heading of the target (GitHub's anchors);
- a path in backquotes (outside indented code blocks) under one of the source
  tree's folders (app/, core/, docs/, ...) that names no file or folder, and a
  bare source file name (`skin.hpp`, `test_viewer_pick.py`) that no file has;
- a comment in the code that names a docs/ file that does not exist, or a
  section of it ("docs/formats.md, \"Timeline scripts\"") that it does not have;
- docs/viewer.md's "Script output" table not listing app/viewer/script_output.hpp's
  lines, the same formats in the same order.
Placeholders are skipped: <name>, {hpp,cpp}, an upper-case word (DIR/, skin_NAME.glsl);
`*` and `.*` match as globs. Usage: test_docs_links.py SOURCE_DIR"""
import fnmatch
import glob
import os
import re
import sys

SOURCE = os.path.realpath(sys.argv[1])
# The folders and root files a path in the docs may name (build/ is the build's, not the tree's).
TREE = {".ci", "app", "assets", "core", "docs", "gpu", "lab", "scripts", "shaders", "tests", "third_party", "tools"}
ROOT_FILES = {"README.md", "CMakeLists.txt", "Makefile", ".clang-format", ".gitignore"}
CODE_EXTENSIONS = (".hpp", ".cpp", ".h", ".c", ".py", ".glsl", ".vert", ".frag", ".geom", ".cmake", ".sh", ".md")
# Files another branch is adding, linked ahead of it: a note while they are missing,
# checked like any other once they exist.
PENDING = {"docs/lab.md": "the lab's branch (issue 29, h6-lab)"}
failures = []


def fail(where, message):
    failures.append(f"{where}: {message}")
    print(f"FAIL: {where}: {message}")


def source_files():
    out = []
    for top in TREE:
        for root, dirs, files in os.walk(os.path.join(SOURCE, top)):
            dirs[:] = [d for d in dirs if d != "__pycache__"]
            out.extend(os.path.join(root, f) for f in files)
    return out


FILES = source_files()
BASENAMES = {os.path.basename(f) for f in FILES}


def slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(path):
    seen, out = {}, set()
    in_fence = False
    for line in open(path, encoding="utf-8"):
        if line.startswith("```"):
            in_fence = not in_fence
        m = re.match(r"(#{1,6})\s+(.*?)\s*#*\s*$", line)
        if m and not in_fence:
            s = slug(m.group(2))
            n = seen.get(s, 0)
            seen[s] = n + 1
            out.add(s if n == 0 else f"{s}-{n}")
    return out


def placeholder(token):
    """<name>, {hpp,cpp} or an upper-case word in a name (DIR/, skin_NAME.glsl, TARGET.dict)."""
    if re.search(r"[<>{}]", token):
        return True
    words = re.findall(r"(?:^|(?<=[/_.]))([A-Z][A-Z0-9]+)(?=[/_.]|$)", token)
    return any(w not in ("README", "LICENSE") for w in words)


def tree_path_exists(token):
    token = re.sub(r":\d+(-\d+)?$", "", token)  # file:line
    path = os.path.join(SOURCE, token.rstrip("/"))
    if "*" in token:
        return bool(glob.glob(path))
    return os.path.exists(path)


def check_backquoted(where, code):
    for word in re.split(r"[\s,;()|\\]+", code):
        word = word.strip(".:'\"")
        if not word or placeholder(word) or word.startswith(("$", "~", "-", "/", "..", "http")):
            continue
        word = re.sub(r"^--[a-z-]+=", "", word)
        top = word.split("/")[0]
        if "/" in word and top in TREE:
            if not tree_path_exists(word):
                fail(where, f"`{word}` names nothing in the tree")
        elif "/" not in word and word.endswith(CODE_EXTENSIONS) and word not in ROOT_FILES:
            if "*" in word:
                if not any(fnmatch.fnmatch(b, word) for b in BASENAMES):
                    fail(where, f"`{word}` matches no file")
            elif word not in BASENAMES:
                fail(where, f"`{word}`: no file has this name")


def check_markdown(path):
    rel = os.path.relpath(path, SOURCE)
    in_fence = in_code = False
    previous_blank = True
    for number, line in enumerate(open(path, encoding="utf-8"), 1):
        where = f"{rel}:{number}"
        blank = not line.strip()
        # An indented code block (commands, scripts) starts after a blank line; a list
        # item's indented lines follow their item.
        in_code = (in_code and (blank or line.startswith("    "))) or (previous_blank and line.startswith("    "))
        previous_blank = blank
        if line.startswith("```"):
            in_fence = not in_fence
            continue
        if in_fence or in_code:
            continue
        for target in re.findall(r"\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)", line):
            if re.match(r"[a-z]+:", target):
                continue  # http:, mailto:
            file_part, _, anchor = target.partition("#")
            target_path = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            if not os.path.exists(target_path):
                pending = PENDING.get(os.path.relpath(target_path, SOURCE))
                if pending:
                    print(f"note: {where}: link to {target}, coming with {pending}")
                else:
                    fail(where, f"link to {target}: no such file")
            elif anchor and target_path.endswith(".md") and anchor not in anchors(target_path):
                fail(where, f"link to {target}: {os.path.relpath(target_path, SOURCE)} has no heading #{anchor}")
        for code in re.findall(r"`([^`]+)`", line):
            check_backquoted(where, code)


def check_code_comments():
    """docs/X.md named in the code, and a "Section" right after it, exist."""
    headings = {}
    for path in FILES:
        if path.endswith(".md") or "/regressions/" in path or os.path.basename(path).endswith(".dict"):
            continue
        if not path.endswith(CODE_EXTENSIONS + (".txt",)) and os.path.basename(path) != "CMakeLists.txt":
            continue
        try:
            text = open(path, encoding="utf-8").read()
        except UnicodeDecodeError:
            continue
        rel = os.path.relpath(path, SOURCE)
        if rel == os.path.relpath(__file__, SOURCE):
            continue
        # A comment's lines joined: "(docs/performance.md,\n// "Start-up")" reads as one.
        joined = re.sub(r"\n\s*(//|#)\s*", " ", text)
        # A heading never starts with a space: "docs/lab.md, " + q.id is code, not a citation.
        for m in re.finditer(r"docs/([\w-]+\.md)(?:(?:,\s*|\s*\(\s*)\"([^\"\s][^\"]*)\")?", joined):
            doc = os.path.join(SOURCE, "docs", m.group(1))
            if not os.path.exists(doc):
                fail(rel, f"names docs/{m.group(1)}, which does not exist")
                continue
            if m.group(2):
                if doc not in headings:
                    headings[doc] = anchors(doc)
                if slug(m.group(2)) not in headings[doc]:
                    fail(rel, f"cites docs/{m.group(1)}, \"{m.group(2)}\": no such heading")


def check_script_output_table():
    """docs/viewer.md's "Script output" table lists the lines of
    app/viewer/script_output.hpp's comment, the same formats in the same order."""
    header = os.path.join(SOURCE, "app", "viewer", "script_output.hpp")
    formats = re.findall(r"^//   (skinlab: .+?)(?:\s{2,}.*)?$", open(header, encoding="utf-8").read(), re.M)
    text = open(os.path.join(SOURCE, "docs", "viewer.md"), encoding="utf-8").read()
    section = text.split("## Script output", 1)[1].split("\n## ", 1)[0] if "## Script output" in text else ""
    rows = re.findall(r"^\| `(skinlab: [^`]+)` \|", section, re.M)
    if not formats:
        fail("app/viewer/script_output.hpp", "no line formats found in its comment")
    if rows != formats:
        fail("docs/viewer.md", "the \"Script output\" table is not the header's lines in order:\n  header: "
             + "\n          ".join(formats) + "\n  table:  " + "\n          ".join(rows))


documents = [os.path.join(SOURCE, "README.md")] + sorted(glob.glob(os.path.join(SOURCE, "docs", "*.md")))
for document in documents:
    check_markdown(document)
check_code_comments()
check_script_output_table()
print(f"{len(documents)} documents checked, {len(failures)} broken references")
sys.exit(1 if failures else 0)
