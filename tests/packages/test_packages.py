"""Every file the build and the tests take from the system comes from a Debian
package that scripts/bootstrap.sh installs, or that one of its packages pulls in
by Depends / Pre-Depends (recursively; not Recommends: the bootstrap installs with
--no-install-recommends), or that every minimal Debian system has (Essential or
Priority required, as `debootstrap --variant=minbase` installs, and apt).

The files, read from the configured build tree and from the tests' sources:
- each absolute path in the link lines (link.txt), each -l library as the compiler
  finds it, and each include directory (flags.make) outside the source and build trees;
- the programs and CMake packages the configuration found (CMakeCache.txt);
- the programs ctest runs (CTestTestfile.cmake), the programs the Python tests start
  (a list literal given to subprocess), the libraries they load by ctypes, the Python
  modules they import (resolved by this interpreter, the one ctest runs them with),
  and the absolute /usr paths the test sources name;
- the absolute /usr paths the programs' own sources (app/, core/, gpu/) name: data
  files they read at run time, such as the plots' font.
Each file and each symbolic link on its way is looked up with `dpkg -S`; the package
that owns it must be in that closure. Usage: test_packages.py BUILD_DIR SOURCE_DIR"""
import ast
import ctypes.util
import importlib.util
import os
import re
import shlex
import shutil
import subprocess
import sys

BUILD, SOURCE = (os.path.realpath(a) for a in sys.argv[1:3])
failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


def own_tree(path):
    real = os.path.realpath(path)
    return any(real == d or real.startswith(d + os.sep) for d in (BUILD, SOURCE))


# --- The bootstrap's list and its closure over the installed packages' Depends.
listed = subprocess.run(["bash", os.path.join(SOURCE, "scripts", "bootstrap.sh"), "--list"], capture_output=True,
                        text=True, check=True).stdout.split()
assert listed, "scripts/bootstrap.sh --list printed no package"

fields = "${Package}\t${db:Status-Abbrev}\t${Essential}\t${Priority}\t${Provides}\t${Pre-Depends}\t${Depends}\n"
installed, provided_by, base = {}, {}, set()
for line in subprocess.run(["dpkg-query", "-W", "-f", fields], capture_output=True, text=True, check=True).stdout.splitlines():
    name, status, essential, priority, provides, predepends, depends = line.split("\t")
    if not status.startswith("ii"):
        continue
    installed[name] = ", ".join(d for d in (predepends, depends) if d)
    for p in provides.split(","):
        if p.strip():
            provided_by.setdefault(p.split()[0].split(":")[0], []).append(name)
    if essential == "yes" or priority == "required" or name == "apt":
        base.add(name)


def satisfiers(relation):
    """The installed packages that can satisfy `name[:arch] [(version)]`: itself or its providers."""
    name = relation.split()[0].split(":")[0]
    return ([name] if name in installed else []) + provided_by.get(name, [])


def closure(roots):
    seen, todo = set(), [r for r in roots if r in installed]
    while todo:
        package = todo.pop()
        if package in seen:
            continue
        seen.add(package)
        for clause in installed[package].split(","):
            if not clause.strip():
                continue
            # "a | b": apt installs the first alternative it can; here, the first one installed.
            for alternative in clause.split("|"):
                found = satisfiers(alternative.strip())
                if found:
                    todo.extend(found)
                    break
    return seen


not_installed = [p for p in listed if p not in installed]
for p in not_installed:
    fail(f"the bootstrap's package {p} is not installed here (run scripts/bootstrap.sh)")
pulled, minimal = closure(listed), closure(base)
available = pulled | minimal
print(f"bootstrap: {len(listed)} packages, {len(pulled)} with their Depends; {len(minimal)} in a minimal system")


# --- The files the build takes from the system.
files = {}  # path -> what uses it


def use(path, why):
    if path and os.path.isabs(path) and not own_tree(path):
        files.setdefault(os.path.normpath(path), why)


def library(name, why):
    """An -l library as the compiler finds it (the shared one first, as ld does)."""
    compiler = cache.get("CMAKE_CXX_COMPILER", "c++")
    for candidate in (f"lib{name}.so", f"lib{name}.a"):
        found = subprocess.run([compiler, f"-print-file-name={candidate}"], capture_output=True, text=True).stdout.strip()
        if os.path.isabs(found) and os.path.exists(found):
            return use(found, why)
    fail(f"-l{name} ({why}): the compiler finds no lib{name}.so or lib{name}.a")


cache = {}
with open(os.path.join(BUILD, "CMakeCache.txt")) as f:
    for line in f:
        m = re.match(r"([A-Za-z0-9_]+):([A-Z]+)=(.*)$", line.rstrip("\n"))
        if m:
            cache[m.group(1)] = m.group(3)
# What the configuration found and the build runs. (GITCOMMAND, MEMORYCHECK_COMMAND and
# the like come with include(CTest) and are used by nothing here; a compiler launcher
# such as ccache is the caller's own choice.)
for key in ("CMAKE_C_COMPILER", "CMAKE_CXX_COMPILER", "CMAKE_AR", "CMAKE_RANLIB", "CMAKE_C_COMPILER_AR",
            "CMAKE_CXX_COMPILER_AR", "CMAKE_C_COMPILER_RANLIB", "CMAKE_CXX_COMPILER_RANLIB", "CMAKE_LINKER",
            "CMAKE_MAKE_PROGRAM", "CMAKE_COMMAND", "CMAKE_CTEST_COMMAND", "PKG_CONFIG_EXECUTABLE", "GLAD_EXECUTABLE",
            "Python3_EXECUTABLE", "_Python3_EXECUTABLE", "STB_INCLUDE_DIR", "_CATCH_DISCOVER_TESTS_SCRIPT"):
    use(cache.get(key, ""), f"CMakeCache.txt {key}")
for key, value in cache.items():
    if key.endswith("_DIR") and os.path.isdir(value) and \
            any(n.lower().endswith("config.cmake") for n in os.listdir(value)):
        use(value, f"CMake package {key}")  # find_package(... CONFIG)
    elif key.startswith("pkgcfg_lib_"):
        use(value, f"pkg-config library {key}")

for directory, subdirectories, names in os.walk(BUILD):
    # Not the tests' own outputs: a build there (install.prefix grades a lab in a private
    # mount) names paths that exist only while that test runs.
    if directory == BUILD and "test-scratch" in subdirectories:
        subdirectories.remove("test-scratch")
    for name in names:
        path = os.path.join(directory, name)
        target = os.path.relpath(directory, BUILD)
        if name == "link.txt":
            for word in shlex.split(open(path).read()):
                if word.startswith("-l") and len(word) > 2:
                    library(word[2:], f"{target}/link.txt")
                elif word.startswith("-L"):
                    use(word[2:], f"{target}/link.txt")
                elif word.startswith("-Wl,"):
                    for part in word[4:].split(","):
                        use(part, f"{target}/link.txt")
                else:
                    use(word, f"{target}/link.txt")
        elif name == "flags.make":
            for line in open(path):
                if re.match(r"(C|CXX)_INCLUDES = ", line):
                    words = shlex.split(line.split("=", 1)[1])
                    for i, word in enumerate(words):
                        if word.startswith("-I"):
                            use(word[2:] or words[i + 1], f"{target}/flags.make")
                        elif word in ("-isystem", "-iquote", "-idirafter"):
                            use(words[i + 1], f"{target}/flags.make")
        elif name == "CTestTestfile.cmake":
            # add_test(NAME "COMMAND" ARGS...): the program ctest starts.
            for m in re.finditer(r'add_test\(\s*(?:\[=*\[.*?\]=*\]|"[^"]*"|\S+)\s+"([^"]+)"', open(path).read()):
                use(m.group(1), f"ctest, {target}/CTestTestfile.cmake")

# --- What the tests take: programs, ctypes libraries, Python modules, /usr paths.
tests_dir = os.path.join(SOURCE, "tests")
local_modules = set()
sources = []
for directory, _, names in os.walk(tests_dir):
    for name in names:
        if name.endswith(".py"):
            local_modules.add(name[:-3])
        if name.endswith((".py", ".cpp", ".hpp")):
            sources.append(os.path.join(directory, name))
# The project's own Python beside the tests (scripts/doc_figures.py), which they import.
local_modules.update(n[:-3] for n in os.listdir(os.path.join(SOURCE, "scripts")) if n.endswith(".py"))

ldconfig = {}
for line in subprocess.run(["/sbin/ldconfig", "-p"], capture_output=True, text=True).stdout.splitlines()[1:]:
    m = re.match(r"\s*(\S+) \((.*)\) => (\S+)", line)
    if m and os.path.exists(m.group(3)):  # the first of a name is the one the loader takes
        ldconfig.setdefault(m.group(1), m.group(3))

modules = set()
for path in sources:
    text = open(path, encoding="utf-8").read()
    rel = os.path.relpath(path, SOURCE)
    for m in re.finditer(r'"(/usr/[^"\s]*)"', text):
        literal = m.group(1)
        while literal and not os.path.exists(literal):
            literal = os.path.dirname(literal.rstrip("/"))
        use(literal, f"named in {rel}")
    if not path.endswith(".py"):
        continue
    for node in ast.walk(ast.parse(text, path)):
        if isinstance(node, ast.Import):
            modules.update((a.name, rel) for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            modules.add((node.module, rel))
        elif isinstance(node, ast.Call):
            func = ast.unparse(node.func)
            first = node.args[0] if node.args else None
            if func.startswith("subprocess.") and isinstance(first, ast.List) and first.elts and \
                    isinstance(first.elts[0], ast.Constant) and isinstance(first.elts[0].value, str):
                program = first.elts[0].value
                found = shutil.which(program)
                if found:
                    use(found, f"started by {rel}")
                else:
                    fail(f"{program} (started by {rel}) is not installed")
            elif func.endswith("find_library") and isinstance(first, ast.Constant):
                found = ldconfig.get(ctypes.util.find_library(first.value) or "")
                if found:
                    use(found, f"loaded by {rel}")
                else:
                    fail(f"lib{first.value} (loaded by {rel}) is not installed")

use(sys.executable, "the interpreter running the Python tests")
for module, rel in sorted(modules):
    top = module.split(".")[0]
    if top in local_modules:
        continue
    spec = importlib.util.find_spec(module)
    if spec is None:
        fail(f"Python module {module} (imported by {rel}) is not installed")
    elif spec.origin and os.path.isabs(spec.origin):
        use(spec.origin, f"Python module {module}, imported by {rel}")
    # else: built into the interpreter, checked above

# --- What the programs read at run time: the /usr paths their sources name.
for top in ("app", "core", "gpu"):
    for directory, _, names in os.walk(os.path.join(SOURCE, top)):
        for name in names:
            if not name.endswith((".cpp", ".hpp")):
                continue
            path = os.path.join(directory, name)
            rel = os.path.relpath(path, SOURCE)
            for m in re.finditer(r'"(/usr/[^"\s]*)"', open(path, encoding="utf-8").read()):
                if os.path.exists(m.group(1)):
                    use(m.group(1), f"read by the programs, named in {rel}")
                else:
                    fail(f"{m.group(1)} (named in {rel}) is not installed")

# --- Which package owns each file (and each link on its way), and is it there?
def aliases(path):
    """The path and its other name on a merged-/usr system (dpkg knows only one)."""
    out = [path]
    for short in ("/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"):
        if path.startswith(short + "/"):
            out.append("/usr" + path)
        elif path.startswith("/usr" + short + "/"):
            out.append(path[4:])
    return out


def hops(path):
    """The path, then each step of its symbolic links (the directories' own links resolved)."""
    out, seen = [], set()
    while path not in seen:
        seen.add(path)
        out.append(path)
        if not os.path.islink(path):
            break
        path = os.path.normpath(os.path.join(os.path.dirname(path), os.readlink(path)))
    real = os.path.realpath(path)
    if real not in seen:
        out.append(real)
    return out


chains = {path: hops(path) for path in files}
queries = sorted({a for chain in chains.values() for hop in chain for a in aliases(hop)})
owners = {}
p = subprocess.run(["dpkg-query", "-S", *queries], capture_output=True, text=True)
for line in p.stdout.splitlines():
    if line.startswith("diversion "):
        continue
    packages, _, path = line.rpartition(": ")
    if path in queries:
        owners.setdefault(path, set()).update(x.strip().split(":")[0] for x in packages.split(","))

for path in sorted(files):
    why, chain = files[path], chains[path]
    found_any = False
    for hop in chain:
        hop_owners = set().union(*(owners.get(a, set()) for a in aliases(hop)))
        if not hop_owners:
            continue
        found_any = True
        if hop_owners & available:
            print(f"{hop}: {', '.join(sorted(hop_owners & available))} ({why})")
        else:
            fail(f"{hop} ({why}) comes from {', '.join(sorted(hop_owners))}, which scripts/bootstrap.sh "
                 f"neither lists nor pulls in")
    if not found_any:
        fail(f"{path} ({why}) belongs to no Debian package (`dpkg -S` finds none of {chain})")

print(f"{len(files)} files checked")
if failures:
    print(f"{len(failures)} problems:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("ok")
