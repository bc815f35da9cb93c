#!/usr/bin/env python3
"""Floating-point operations per element of the FE kernels, counted from the
compiled code: each target's hex8 one-point pass (elastic and damping forces
in one pass) and membrane force pass, disassembled with objdump, their
vector arithmetic instructions counted (a fused multiply-add counts two
operations, one lane-wide operation one per lane) and divided by the
elements one pass of the loop body evaluates (the target's width). The loop
bodies have no data-dependent branches but the per-lane bookkeeping, so the
static count is the count per evaluation; the padded lanes of a block's last
group are not subtracted.

Usage: scripts/kernel_flops.py [BINARY]   (default build/bench_fe)
Prints one line per target and kernel; exit status 2 if the binary has no
kernels or objdump is missing.
"""
import re
import shutil
import subprocess
import sys

WIDTH = {"avx512": 8, "avx2": 4, "sse2": 2, "neon": 2, "generic": 2}
# (mangled-name pattern, what) per kernel; the namespace is catapult::fe::<target>.
KERNELS = [
    (r"onePointPassILb1ELb1EDv", "hex8 one-point, elastic + damping"),
    (r"quadPassILb1EEEd", "membrane forces"),
]
FMA = re.compile(r"^v?f(n)?m(add|sub)(sub|add)?[0-9]*[ps]d$")
ONE = re.compile(r"^v?(add|sub|mul|div|sqrt|min|max)[ps]d$")
# AArch64 NEON: fmla/fmls are fused; fadd, fsub, fmul, fdiv one per lane.
NEON_FMA = re.compile(r"^f(mla|mls)$")
NEON_ONE = re.compile(r"^f(add|sub|mul|div|min|max)$")


def count(lines):
    flops = 0
    for line in lines:
        parts = line.split("\t")  # "  address:", "mnemonic operands"
        if len(parts) < 2 or not parts[-1].split():
            continue
        mnemonic = parts[-1].split()[0]
        operands = parts[-1][len(mnemonic):]
        if mnemonic.endswith("sd") or mnemonic.endswith("ss"):
            lanes = 1  # scalar (the per-lane sums of energy)
        elif "%zmm" in operands:
            lanes = 8
        elif "%ymm" in operands:
            lanes = 4
        elif "%xmm" in operands or ".2d" in operands:
            lanes = 2
        else:
            lanes = 1
        if FMA.match(mnemonic) or NEON_FMA.match(mnemonic):
            flops += 2 * lanes
        elif ONE.match(mnemonic) or NEON_ONE.match(mnemonic):
            flops += lanes
    return flops


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "build/bench_fe"
    if not shutil.which("objdump"):
        print("kernel_flops: objdump (binutils) is missing", file=sys.stderr)
        return 2
    try:
        asm = subprocess.run(["objdump", "-d", "--no-show-raw-insn", binary], capture_output=True, text=True,
                             check=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        print(f"kernel_flops: cannot disassemble {binary}: {e}", file=sys.stderr)
        return 2
    functions = {}
    name = None
    for line in asm.splitlines():
        m = re.match(r"^[0-9a-f]+ <(.*)>:$", line)
        if m:
            name = m.group(1)
            functions[name] = []
        elif name is not None:
            functions[name].append(line)
    found = 0
    for target, width in WIDTH.items():
        prefix = f"_ZN8catapult2fe{len(target)}{target}"
        for pattern, what in KERNELS:
            for fname, body in functions.items():
                if fname.startswith(prefix) and re.search(pattern, fname):
                    flops = count(body)
                    print(f"{target:7s} {what}: {flops / width:.0f} floating-point operations per element "
                          f"({flops} per pass of {width})")
                    found += 1
                    break
    if not found:
        print(f"kernel_flops: no FE kernels in {binary}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
