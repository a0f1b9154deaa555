#!/usr/bin/env python3
"""Computes the expectations of tests/conformance/*.c with gcc (LP64).

Every program is compiled with gcc (`-std=gnu99 -w`, or `-std=gnu89` when the
file contains `// gcc: gnu89`), its `main` renamed and called from a driver
that prints main's full `int` result; the program's stdout becomes the
`// expect-output:` lines. Without arguments the headers of every file are
checked; with `--write FILE...` the headers of the given files are
(re)written. psaltria is never consulted.
"""
import os, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CONF = os.path.join(HERE, "conformance")
INCLUDE = os.path.join(HERE, "include")
BUILTIN = os.path.join(HERE, "..", "include")  # um_types.h; after the system headers
PRELUDE = """#include <stdbool.h>
typedef signed char s8; typedef unsigned char u8; typedef short s16;
typedef unsigned short u16; typedef int s32; typedef unsigned u32;
typedef long s64; typedef unsigned long u64; typedef float f32; typedef double f64;
"""
DRIVER = """#include <stdio.h>
int conf_main_(void);
int main(void) { int r = conf_main_(); fflush(stdout); fprintf(stderr, "%d", r); return 0; }
"""


def gcc_run(path):
    src = open(path).read()
    std = "-std=gnu89" if "// gcc: gnu89" in src else "-std=gnu99"
    with tempfile.TemporaryDirectory() as d:
        pre = os.path.join(d, "prelude.h")
        drv = os.path.join(d, "driver.c")
        exe = os.path.join(d, "a.out")
        open(pre, "w").write(PRELUDE)
        open(drv, "w").write(DRIVER)
        obj = os.path.join(d, "t.o")
        subprocess.run(["gcc", std, "-w", "-O0", "-include", pre, "-I", INCLUDE, "-idirafter", BUILTIN,
                        "-DTEST_DEFINE=7", "-Dmain=conf_main_", "-c", path, "-o", obj],
                       check=True)
        subprocess.run(["gcc", "-w", obj, drv, "-lm", "-o", exe], check=True)
        # stdin is empty, as in the sandbox.
        p = subprocess.run([exe], capture_output=True, check=True, stdin=subprocess.DEVNULL)
        return int(p.stderr.decode()), p.stdout.decode("latin-1")


def headers(ret, out):
    lines = [f"// expect: {ret}"]
    if out:
        if not out.endswith("\n"):
            raise SystemExit("output must end with a newline")
        for l in out[:-1].split("\n"):
            lines.append(f"// expect-output: {l}" if l else "// expect-output:")
    return lines


def split(src):
    ls = src.split("\n")
    body = [l for l in ls[1:] if not (l.startswith("// expect:") or l.startswith("// expect-output:"))]
    return ls[0], body


def main():
    args = sys.argv[1:]
    write = args[:1] == ["--write"]
    files = args[1:] if write else sorted(
        os.path.join(CONF, f) for f in os.listdir(CONF) if f.endswith(".c"))
    bad = 0
    for f in files:
        src = open(f).read()
        try:
            ret, out = gcc_run(f)
        except (subprocess.CalledProcessError, ValueError) as e:
            bad += 1
            print(f"FAILED {os.path.basename(f)}: {e}")
            continue
        first, body = split(src)
        new = "\n".join([first] + headers(ret, out) + body)
        if write:
            open(f, "w").write(new)
        elif new != src:
            bad += 1
            print(f"MISMATCH {os.path.basename(f)}: gcc gives {ret} / {out!r}")
    print(f"{len(files)} files, {bad} mismatches")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
