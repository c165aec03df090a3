#!/usr/bin/env python3
"""Joins bench transcripts and callgraph.py outputs into the markdown table bench.sh prints.

Usage: table.py M4F_BENCH_LOG M0_BENCH_LOG M4F_CALLGRAPH M0_CALLGRAPH
"""
import sys

ORDER = ["to_textbook", "to_zyx", "to_ano", "from_textbook", "from_zyx", "from_ano",
         "normalize", "to_dcm", "dcm_to_quaternion", "naive_ano_asinf", "all f32 hot functions"]
LABEL = {
    "to_textbook": "`to_textbook_euler`",
    "to_zyx": "`to_zyx_euler`",
    "to_ano": "`to_ano_euler`",
    "from_textbook": "`TextbookEuler::to_quaternion`",
    "from_zyx": "`ZyxEuler::to_quaternion`",
    "from_ano": "`AnoEuler::to_quaternion`",
    "normalize": "`try_normalize`",
    "to_dcm": "`to_dcm`",
    "dcm_to_quaternion": "`Dcm::try_to_quaternion`",
    "naive_ano_asinf": "naive ANO port, `libm::asinf` (not the crate)",
    "all f32 hot functions": "all of the above from the crate, together",
}


def bench(path):
    out = {}
    for line in open(path):
        parts = line.split()
        if len(parts) == 4 and parts[0] == "bench":
            out[(parts[2], parts[1])] = parts[3]
    return out


def graph(path):
    out = {}
    for line in open(path):
        f = line.rstrip("\n").split("\t")
        if len(f) >= 5 and "/" not in f[1]:
            out[(f[0], f[1])] = (f[3], f[4])
    return out


def main(m4f_log, m0_log, m4f_graph, m0_graph):
    b4, b0, g4, g0 = bench(m4f_log), bench(m0_log), graph(m4f_graph), graph(m0_graph)
    keys = set(b4) | set(g4)
    rank = {name: i for i, name in enumerate(ORDER)}
    print("| function | backend | Cortex-M4F instructions/call | Cortex-M0 instructions/call "
          "| M4F .text bytes | M0 .text bytes | soft-double linked on M4F |")
    print("|---|---|--:|--:|--:|--:|---|")
    for fn, be in sorted(keys, key=lambda k: (rank.get(k[0], 99), k[1])):
        if fn not in rank:
            continue
        soft = g4.get((fn, be), ("", "-"))[1]
        soft_text = f"yes ({len(soft.split(','))} routines)" if soft != "-" else "no"
        print(f"| {LABEL.get(fn, fn)} | {be} | {b4.get((fn, be), '')} | {b0.get((fn, be), '')} "
              f"| {g4.get((fn, be), ('',))[0]} | {g0.get((fn, be), ('',))[0]} | {soft_text} |")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
