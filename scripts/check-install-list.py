#!/usr/bin/env python3
"""Fails when the build relies on a Debian file that scripts/debian-packages.txt does not bring.

A fresh Debian 12 machine gets the listed packages and their Depends (install-deps.sh installs
with --no-install-recommends), plus the base system. A used machine may have more: a Recommends
installed by hand or by another project. This check makes the used machine tell: every file the
builds used (the compilers' header dependencies, the link lines' libraries, the sanitizer
runtime clang links, the tools the test command runs) must belong to a package of that closure.

Usage: check-install-list.py BUILD_DIR [BUILD_DIR ...]
"""
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TOOLS = ["cmake", "ctest", "c++", "g++", "clang++", "clang-format", "clang-tidy", "git",
         "mpirun", "idlc", "chromium", "node", "npm"]
# Files the test command names by path (the sanitizers' symbolizer: llvm-14's, as Debian's
# unversioned /usr/bin/llvm-symbolizer comes with the `llvm` package, which is not listed).
FILES = ["/usr/lib/llvm-14/bin/llvm-symbolizer"]


def listed_packages():
    """The list, and Node.js with npm, which install-deps.sh adds unless the machine has them."""
    with open(os.path.join(ROOT, "scripts", "debian-packages.txt")) as f:
        names = [l.strip() for l in f if l.strip() and not l.lstrip().startswith("#")]
    return names + ["nodejs", "npm"]


def depends_closure(packages):
    """The packages, their Depends and Pre-Depends, recursively (virtual names included)."""
    out = subprocess.run(["apt-cache", "depends", "--recurse", "--no-recommends", "--no-suggests",
                          "--no-conflicts", "--no-breaks", "--no-replaces", "--no-enhances",
                          *packages], capture_output=True, text=True, check=True).stdout
    names = {l.strip().strip("<>") for l in out.splitlines() if l and not l[0].isspace()}
    names |= {l.split()[-1].strip("<>") for l in out.splitlines() if l.startswith("    ")}
    return {n.split(":")[0] for n in names}


def base_system():
    """What a minimal debootstrap has before anything is installed: Essential and required."""
    out = subprocess.run(["dpkg-query", "-W", "-f=${Package} ${Essential} ${Priority}\n"],
                         capture_output=True, text=True, check=True).stdout
    base = {"apt"}
    for line in out.splitlines():
        name, essential, priority = (line.split() + ["", ""])[:3]
        if essential == "yes" or priority == "required":
            base.add(name.split(":")[0])
    return base


def file_owners():
    """Path -> owning packages, from dpkg's file lists."""
    owners = {}
    for path in glob.glob("/var/lib/dpkg/info/*.list"):
        package = os.path.basename(path)[:-len(".list")].split(":")[0]
        with open(path, errors="replace") as f:
            for line in f:
                owners.setdefault(line.rstrip("\n"), set()).add(package)
    return owners


def build_files(build_dirs):
    """System files the builds read: header dependencies and link-line libraries under /usr."""
    files = set()
    for build in build_dirs:
        for dep in glob.glob(os.path.join(build, "**", "*.o.d"), recursive=True) + \
                glob.glob(os.path.join(build, "**", "compiler_depend.make"), recursive=True):
            with open(dep, errors="replace") as f:
                files |= set(re.findall(r"(/usr/[^\s:\\]+)", f.read()))
        for link in glob.glob(os.path.join(build, "**", "link.txt"), recursive=True):
            with open(link) as f:
                files |= set(re.findall(r"(/usr/\S+\.(?:so|a)(?:\.[0-9.]+)?)\b", f.read()))
    return files


def sanitizer_runtime():
    """The runtime files clang's driver links for -fsanitize=address,undefined."""
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "t.cpp")
        open(src, "w").write("int main() { return 0; }\n")
        out = subprocess.run(["clang++", "-fsanitize=address,undefined", "-###", src,
                              "-o", os.path.join(tmp, "t")], capture_output=True, text=True).stderr
    return set(re.findall(r'"(/[^"]*libclang_rt[^"]*\.a)"', out))


def tool_files():
    tools = {shutil.which(t) or f"(missing tool) {t}" for t in TOOLS}
    return tools | {f if os.path.exists(f) else f"(missing tool) {f}" for f in FILES}


def candidates(path):
    """The path as dpkg may list it: itself, its resolved target, and merged-/usr aliases."""
    seen = []
    for p in (path, os.path.realpath(path)):
        for q in (p, os.path.normpath(p)):
            seen.append(q)
            m = re.match(r"^/usr(/(?:lib|lib64|bin|sbin)/.*)$", q)
            if m:
                seen.append(m.group(1))
    return seen


def undocumented(packages):
    """Listed packages that the README's set-up line or DESIGN's dependency list leaves out."""
    missing = []
    for doc in ("README.md", os.path.join("docs", "DESIGN.md")):
        with open(os.path.join(ROOT, doc)) as f:
            words = set(re.findall(r"[a-z0-9][a-z0-9.+-]*[a-z0-9]", f.read()))
        missing += [f"{p}: not named in {doc}" for p in packages if p not in words]
    return missing


def main(build_dirs):
    closure = depends_closure(listed_packages()) | base_system()
    owners = file_owners()
    needed = build_files(build_dirs) | sanitizer_runtime() | tool_files()
    problems, unowned = undocumented(listed_packages()), 0
    for path in sorted(needed):
        if path.startswith("(missing tool)"):
            problems.append(f"{path[15:]}: not installed (not on PATH or missing)")
            continue
        found = set().union(*(owners.get(c, set()) for c in candidates(path)))
        if not found:
            unowned += 1  # not from a Debian package (a Node.js of the machine's, /etc/alternatives)
        elif not found & closure:
            problems.append(f"{path}: from {', '.join(sorted(found))}, which "
                            "scripts/debian-packages.txt neither names nor depends on")
    if not needed - {p for p in needed if p.startswith("(missing")}:
        problems.append("no build files found: run after the builds")
    for p in problems:
        print(f"check-install-list: {p}", file=sys.stderr)
    print(f"check-install-list: {len(needed)} files the builds use, {unowned} from no Debian "
          f"package, {len(problems)} outside the install list", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: check-install-list.py BUILD_DIR [BUILD_DIR ...]")
    sys.exit(main(sys.argv[1:]))
