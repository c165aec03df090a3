#!/usr/bin/env python3
"""Static call graph of a firmware ELF, from `llvm-objdump -d -C` and `llvm-nm -C -S`.

For every root function (the `#[inline(never)]` wrappers in firmware/src/hot.rs and naive.rs)
prints a tab-separated line:

    function <TAB> backend <TAB> own bytes <TAB> inclusive bytes <TAB> soft-double routines
    reachable (comma list, `-` for none) <TAB> root symbol

where function/backend are the names bench.rs prints (`to_zyx`/`libm`; `-` for no backend).

Inclusive bytes are the sizes of every function reachable from the root by direct branches
(bl, b.w tail calls, conditional branches into other functions), the root included: the flash
that root costs a firmware that calls nothing else. Soft-double routines are the compiler's
f64 emulation (`__aeabi_d*`, `__aeabi_*2d`, `__adddf3`, `__muldf3`, `__truncdfsf2`, ...).

Usage: callgraph.py OBJDUMP NM ELF
"""
import bisect
import re
import subprocess
import sys

HEADER = re.compile(r"^([0-9a-f]+) <(.+)>:$")
BRANCH = re.compile(r"^\s*([0-9a-f]+):\s+(b[a-z.]*)\s+0x([0-9a-f]+)\b")
ROOT = re.compile(r"^attitude_firmware::(hot|naive)::")


def last_segment(name):
    """`compiler_builtins::float::mul::__muldf3` -> `__muldf3`; generic arguments dropped."""
    depth, cut = 0, len(name)
    for i, ch in enumerate(name):
        if ch == "<":
            depth += 1
        elif ch == ">":
            depth -= 1
        elif ch == ":" and depth == 0:
            cut = i
    base = name[cut + 1 :] if cut < len(name) else name
    return base.split("<")[0].strip(":")


def is_soft_double(name):
    s = last_segment(name)
    if s.startswith("__aeabi_d") or re.fullmatch(r"__aeabi_[a-z0-9]+2d", s):
        return True
    # __adddf3 __subdf3 __muldf3 __divdf3 __extendsfdf2 __truncdfsf2 __fixdfsi __floatsidf __eqdf2 ...
    return s.startswith("__") and "df" in s


def main(objdump, nm, elf):
    sizes = {}
    for line in subprocess.run([nm, "-C", "-S", "--defined-only", elf], check=True,
                               capture_output=True, text=True).stdout.splitlines():
        parts = line.split(" ", 3)
        if len(parts) == 4 and parts[2].lower() == "t":
            sizes[parts[3]] = int(parts[1], 16)
    dis = subprocess.run([objdump, "-d", "-C", "--no-show-raw-insn", elf], check=True,
                         capture_output=True, text=True).stdout
    starts, names, targets = [], [], []
    for line in dis.splitlines():
        m = HEADER.match(line)
        if m:
            starts.append(int(m.group(1), 16))
            names.append(m.group(2))
            targets.append(set())
            continue
        m = BRANCH.match(line)
        # Alignment padding after a function disassembles as junk: only read within its size.
        if m and names and int(m.group(1), 16) < starts[-1] + sizes.get(names[-1], 1 << 32):
            targets[-1].add(int(m.group(3), 16))
    # A branch target belongs to the function whose start is the last one at or below it.
    calls = {}
    for i, name in enumerate(names):
        callees = calls.setdefault(name, set())
        for t in targets[i]:
            j = bisect.bisect_right(starts, t) - 1
            if j >= 0 and j != i:
                callees.add(names[j])
    def reachable(roots):
        seen, stack = set(), list(roots)
        while stack:
            f = stack.pop()
            if f in seen:
                continue
            seen.add(f)
            stack.extend(calls.get(f, ()))
        return seen

    def line(function, backend, root, own, seen):
        inclusive = sum(sizes.get(f, 0) for f in seen)
        soft = sorted({last_segment(f) for f in seen if is_soft_double(f)})
        print(f"{function}\t{backend}\t{own}\t{inclusive}\t{','.join(soft) or '-'}\t{root}")

    roots = sorted(n for n in calls if ROOT.match(n))
    for root in roots:
        function, backend = key(root)
        line(function, backend, root, sizes.get(root, 0), reachable([root]))
    # Everything the crate's f32 hot functions need together (shared libm code counted once).
    hot_f32 = [r for r in roots if r.startswith("attitude_firmware::hot::") and "<f32" in r]
    line("all f32 hot functions", "-", "-", 0, reachable(hot_f32))


def key(root):
    """(function, backend) as bench.rs names them, from a v0-demangled root symbol."""
    if root.startswith("attitude_firmware::naive::"):
        return "naive_" + root.split("::")[2].replace("ano_with_asinf", "ano_asinf"), "-"
    name = root.split("::")[2]
    args = root.split("<", 1)[1].rstrip(">").split(", ") if "<" in root else []
    precision = args[0] if args else ""
    backend = args[1].split("::")[-1].lower() if len(args) > 1 else "-"
    if precision != "f32":
        backend = f"{backend}/{precision}"
    return name, backend


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
