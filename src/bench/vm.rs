//! `ultraport bench vm`: the Psaltria VM against Lua 5.4 (`lua5.4`) on the same algorithms.
//!
//! The programs live in `bench/vm/` (`<kernel>.c` and `<kernel>.lua`, same algorithm, same printed
//! checksum, which is verified). Carmina runs in process: compiled once, then `Instance::call` of
//! `main` is timed in thread CPU time (the clock Lua's `os.clock()` reads). Lua runs as a
//! subprocess that times its kernel with `os.clock()` and prints the time, so process start-up is
//! excluded. A kernel runs in rounds (7, quick 3, after a warm-up round), each round Carmina
//! metered, Carmina unmetered and Lua one after the other; times are medians over the rounds, and
//! the ratios (Carmina / Lua, metered / unmetered) medians of the per-round ratios, so that load
//! drifting on a shared machine hits both sides of a ratio alike.
//!
//! What is timed is the same for both languages: every buffer, table and tree a kernel uses is
//! allocated and initialised by the timed code (`malloc` in Carmina, table constructors in Lua),
//! never by the instance's set-up, and each full-size run takes well over 0.2 s, so the clock's
//! step does not matter. The kernels: `fib` (calls), `loop` (integer arithmetic), `sieve` (byte
//! array), `nbody` (doubles in structs), `strings` (bytes), and the Benchmarks Game's
//! `binarytrees` (allocation: `malloc`/`free` against Lua's garbage collector), `fannkuch`
//! (small arrays, permutations), `spectralnorm` (double loops and calls), `mandelbrot` (double
//! arithmetic); `hostcalls` is a tabula-like loop of calls into the embedder (two host functions
//! bound by name per step, as ALI is; in Lua the C functions `math.abs` and `math.max`).
//! `ULTRAPORT_BENCH_KERNELS=a,b` measures only those kernels.
//!
//! Metrics: `<kernel>_carmina_s`, `<kernel>_lua_s`, `<kernel>_ratio` (Carmina / Lua, metering on),
//! `<kernel>_carmina_unmetered_s`, `<kernel>_metering_overhead` (on / off − 1) and
//! `metering_overhead` (geometric mean over the kernels), `<kernel>_instructions` and
//! `instructions_per_s` (IR instructions per second, metering on, all kernels), and
//! `compile_mb_per_s` (compiling a generated source of more than 1 MB). The compiling tier
//! (`Tier::Compiled`, metering on) runs in each round too, after the interpreter: its checksum and
//! its instruction count must be the interpreter's; `<kernel>_compiled_s`,
//! `<kernel>_compiled_ratio` (compiled / Lua), `<kernel>_compiled_speedup` (interpreter /
//! compiled, per round), `<kernel>_compiled_metering_overhead` (compiled metered / compiled
//! unmetered − 1; geometric mean `compiled_metering_overhead`), `<kernel>_jit_compile_s` (compiling the program to native code, once,
//! not in the timed runs) and `compiled_ratio_max`. Where `luajit` (LuaJIT 2.1) is installed and
//! parses a kernel's Lua (fib, sieve, nbody, fannkuch: the others use Lua 5.3 operators), it runs
//! in each round as well: `<kernel>_luajit_s`, `<kernel>_luajit_ratio` (LuaJIT / Lua 5.4).

use std::path::Path;
use std::process::Command;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use psaltria::{
    CompileOptions, Host, HostError, Instance, Limits, NoIncludes, Program, Tier, Value,
};

use super::{Report, median_time};

/// (name, Carmina source, Lua source, full size, quick size). Full sizes keep every run above
/// 0.2 s on a fast core (0.4–0.8 s on the 2-core development VM).
const KERNELS: &[(&str, &str, &str, u32, u32)] = &[
    (
        "fib",
        include_str!("../../bench/vm/fib.c"),
        include_str!("../../bench/vm/fib.lua"),
        35,
        27,
    ),
    (
        "loop",
        include_str!("../../bench/vm/loop.c"),
        include_str!("../../bench/vm/loop.lua"),
        5_000,
        1_000,
    ),
    (
        "sieve",
        include_str!("../../bench/vm/sieve.c"),
        include_str!("../../bench/vm/sieve.lua"),
        1_000_000,
        100_000,
    ),
    (
        "nbody",
        include_str!("../../bench/vm/nbody.c"),
        include_str!("../../bench/vm/nbody.lua"),
        250_000,
        20_000,
    ),
    (
        "strings",
        include_str!("../../bench/vm/strings.c"),
        include_str!("../../bench/vm/strings.lua"),
        1_500,
        100,
    ),
    (
        "binarytrees",
        include_str!("../../bench/vm/binarytrees.c"),
        include_str!("../../bench/vm/binarytrees.lua"),
        14,
        8,
    ),
    (
        "fannkuch",
        include_str!("../../bench/vm/fannkuch.c"),
        include_str!("../../bench/vm/fannkuch.lua"),
        9,
        7,
    ),
    (
        "spectralnorm",
        include_str!("../../bench/vm/spectralnorm.c"),
        include_str!("../../bench/vm/spectralnorm.lua"),
        500,
        100,
    ),
    (
        "mandelbrot",
        include_str!("../../bench/vm/mandelbrot.c"),
        include_str!("../../bench/vm/mandelbrot.lua"),
        800,
        150,
    ),
    (
        "hostcalls",
        include_str!("../../bench/vm/hostcalls.c"),
        include_str!("../../bench/vm/hostcalls.lua"),
        6_000_000,
        500_000,
    ),
];

const LUA: &str = "lua5.4";
/// LuaJIT 2.1 (Lua 5.1 syntax): it runs the kernels whose Lua needs no 5.3 operators.
const LUAJIT: &str = "luajit";

/// A host function of the kernels (the `hostcalls` kernel's stand-ins for ALI).
type HostFn = fn(&[Value]) -> Result<Value, HostError>;

/// The host functions a kernel may import, by name and signature (`i32` in, `i32` out): what
/// Lua's `math.abs` and `math.max` do.
const HOST_FUNCTIONS: &[(&str, usize, HostFn)] = &[
    ("host_abs", 1, |a| Ok(Value::I32(int(a, 0)?.wrapping_abs()))),
    ("host_max", 2, |a| {
        Ok(Value::I32(int(a, 0)?.max(int(a, 1)?)))
    }),
];

fn int(args: &[Value], i: usize) -> Result<i32, HostError> {
    match args.get(i) {
        Some(Value::I32(v)) => Ok(*v),
        other => Err(HostError(format!(
            "argument {i}: expected an int, got {other:?}"
        ))),
    }
}

/// The embedder of the kernels: each import bound by name to [`HOST_FUNCTIONS`] once, before
/// anything is timed, so a call costs what an embedder's table dispatch costs.
struct BenchHost(Vec<HostFn>);

impl BenchHost {
    fn bind(prog: &Program) -> Result<BenchHost> {
        prog.imports()
            .iter()
            .map(|imp| {
                HOST_FUNCTIONS
                    .iter()
                    .find(|(name, arity, _)| *name == imp.name && *arity == imp.params.len())
                    .map(|&(_, _, f)| f)
                    .with_context(|| {
                        format!(
                            "no host function `{}` with {} arguments",
                            imp.name,
                            imp.params.len()
                        )
                    })
            })
            .collect::<Result<_>>()
            .map(BenchHost)
    }
}

impl Host for BenchHost {
    fn call(&mut self, import: usize, args: &[Value]) -> Result<Value, HostError> {
        match self.0.get(import) {
            Some(f) => f(args),
            None => Err(HostError(format!("no import {import}"))),
        }
    }
}

fn limits(metered: bool, tier: Tier) -> Limits {
    Limits {
        // `u64::MAX` selects the unmetered dispatch loop.
        instructions_per_call: if metered { 1 << 40 } else { u64::MAX },
        memory_bytes: 16 << 20,
        tier,
        ..Limits::default()
    }
}

fn compile(name: &str, src: &str, n: u32) -> Result<Program> {
    let opts = CompileOptions {
        limits: limits(true, Tier::Interpreter),
        resolver: &NoIncludes,
        defines: vec![("N".to_string(), n.to_string())],
        std: Default::default(),
    };
    psaltria::compile(&format!("bench/vm/{name}.c"), src, &opts).map_err(|e| anyhow::anyhow!("{e}"))
}

/// Thread CPU time (`clock_gettime(CLOCK_THREAD_CPUTIME_ID)`, nanosecond resolution), so that
/// Carmina is timed on the same kind of clock as Lua's `os.clock()` (process CPU time): on a
/// loaded machine wall-clock time would also count the time the thread spends descheduled.
/// (`/proc/thread-self/schedstat`, used before, advances in scheduler ticks on some kernels:
/// 4 ms steps, several per cent of a kernel's time.)
struct Clock(cpu_time::ThreadTime);

impl Clock {
    fn start() -> Clock {
        Clock(cpu_time::ThreadTime::now())
    }
    fn elapsed_s(&self) -> f64 {
        self.0.elapsed().as_secs_f64()
    }
}

/// One timed run of `main` in a fresh instance (creation, and compilation for the compiled tier,
/// not timed): time, output, instructions.
fn run_once(prog: &Arc<Program>, metered: bool, tier: Tier) -> Result<(f64, String, u64)> {
    let mut host = BenchHost::bind(prog)?;
    let mut inst = Instance::new(Arc::clone(prog), limits(metered, tier))
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let clock = Clock::start();
    inst.call(&mut host, "main", &[])
        .map_err(|e| anyhow::anyhow!("carmina: {e}"))?;
    let t = clock.elapsed_s();
    Ok((t, inst.take_output(), inst.last_call_instructions()))
}

/// One round of a kernel: Carmina metered, Carmina unmetered, Carmina compiled (metered), Lua
/// and LuaJIT (where it runs the kernel), each timed by itself.
struct Round {
    on: f64,
    off: f64,
    compiled: f64,
    compiled_off: f64,
    lua: f64,
    luajit: Option<f64>,
}

/// The median of `v` (not empty).
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Runs a kernel in `reps` rounds after a warm-up round, each round Carmina metered, Carmina
/// unmetered and Lua one after the other, so that drifting machine load (this VM's neighbours)
/// hits all three alike and the per-round ratios cancel it. Checks that all three print the same
/// checksum; returns the rounds and the metered run's instruction count and checksum.
fn run_rounds(
    name: &str,
    prog: &Arc<Program>,
    lua: &Path,
    n: u32,
    reps: usize,
    luajit: bool,
) -> Result<(Vec<Round>, u64, String)> {
    let mut rounds = Vec::new();
    let (mut instrs, mut sum) = (0, String::new());
    for k in 0..=reps.max(1) {
        let (on, out, count) = run_once(prog, true, Tier::Interpreter)?;
        let (off, out_off, _) = run_once(prog, false, Tier::Interpreter)?;
        let (compiled, out_jit, count_jit) = run_once(prog, true, Tier::Compiled)?;
        let (compiled_off, out_jit_off, _) = run_once(prog, false, Tier::Compiled)?;
        let (lua_s, lua_sum) = run_lua_once(LUA, name, lua, n)?;
        let luajit = match luajit {
            true => run_lua_once(LUAJIT, name, lua, n).ok(),
            false => None,
        };
        let got = out.trim();
        if got != lua_sum
            || out_off.trim() != got
            || out_jit.trim() != got
            || out_jit_off.trim() != got
        {
            bail!(
                "{name}: Carmina printed `{got}` (unmetered `{}`, compiled `{}`), Lua printed `{lua_sum}`",
                out_off.trim(),
                out_jit.trim()
            );
        }
        if count_jit != count {
            bail!(
                "{name}: the compiled tier counted {count_jit} instructions, the interpreter {count}"
            );
        }
        if let Some((_, s)) = &luajit
            && s != got
        {
            bail!("{name}: LuaJIT printed `{s}`, Carmina `{got}`");
        }
        if k > 0 {
            rounds.push(Round {
                on,
                off,
                compiled,
                compiled_off,
                lua: lua_s,
                luajit: luajit.map(|(t, _)| t),
            });
        }
        (instrs, sum) = (count, got.to_string());
    }
    Ok((rounds, instrs, sum))
}

/// One run of a Lua kernel by `lua` (Lua 5.4 or LuaJIT): the time it reports for itself and
/// its checksum line.
fn run_lua_once(lua: &str, name: &str, path: &Path, n: u32) -> Result<(f64, String)> {
    let out = Command::new(lua)
        .arg(path)
        .arg(n.to_string())
        .output()
        .with_context(|| format!("running `{lua}`"))?;
    if !out.status.success() {
        bail!(
            "{lua} {name}.lua failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    let mut lines = text.lines();
    let checksum = lines.next().unwrap_or_default().trim().to_string();
    let t: f64 = lines
        .next()
        .and_then(|l| l.trim().parse().ok())
        .with_context(|| format!("{name}.lua printed no time: {text}"))?;
    Ok((t, checksum))
}

/// A generated Carmina source of at least `bytes` bytes: many small functions.
fn big_source(bytes: usize) -> String {
    let mut s = String::with_capacity(bytes + 4096);
    s.push_str("int table[64];\n");
    let mut i = 0;
    while s.len() < bytes {
        s.push_str(&format!(
            "static int f{i}(int a, int b)\n{{\n    int s = 0, k;\n    for (k = 0; k < a; k++) {{\n        \
             if ((k & 3) == {m}) s += table[k & 63] * b;\n        else s ^= k + {i};\n    }}\n    \
             while (s > 1000) s = s / 3 - b;\n    return s + (a < b ? a : b);\n}}\n",
            m = i % 4
        ));
        i += 1;
    }
    s.push_str("int main(void) { return f0(3, 4); }\n");
    s
}

pub fn run(quick: bool) -> Result<Report> {
    if Command::new(LUA).arg("-v").output().is_err() {
        bail!(
            "`{LUA}` not found: the VM benchmark compares against Lua 5.4 (`apt-get install lua5.4`)"
        );
    }
    let mut report = Report::new("vm", quick);
    let lua_dir = super::TempDir::new("vm")?;
    let reps = if quick { 3 } else { 7 };
    let mut overheads = Vec::new();
    let mut compiled_ratios = Vec::new();
    let mut compiled_overheads: Vec<f64> = Vec::new();
    let has_luajit = Command::new(LUAJIT).arg("-v").output().is_ok();
    let mut total_instrs = 0u64;
    let mut total_time = 0.0;
    // `ULTRAPORT_BENCH_KERNELS=a,b` measures only those kernels.
    let only = std::env::var("ULTRAPORT_BENCH_KERNELS").ok();
    let only: Option<Vec<&str>> = only.as_deref().map(|v| v.split(',').collect());
    for &(name, c_src, lua_src, full, small) in KERNELS {
        if only.as_ref().is_some_and(|o| !o.contains(&name)) {
            continue;
        }
        let n = if quick { small } else { full };
        let prog = Arc::new(compile(name, c_src, n)?);
        // Compiling to native code, once per program (the first compiled instance does it).
        let t0 = std::time::Instant::now();
        Instance::new(Arc::clone(&prog), limits(true, Tier::Compiled))
            .map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
        let jit_compile = t0.elapsed().as_secs_f64();
        let lua_path = lua_dir.0.join(format!("{name}.lua"));
        std::fs::write(&lua_path, lua_src)?;
        // LuaJIT where it parses the kernel (a short run tells).
        let luajit = has_luajit && run_lua_once(LUAJIT, name, &lua_path, small.min(20)).is_ok();
        let (rounds, instrs, sum) = run_rounds(name, &prog, &lua_path, n, reps, luajit)?;
        let sum = sum.as_str();
        let on = median(rounds.iter().map(|r| r.on).collect());
        let off = median(rounds.iter().map(|r| r.off).collect());
        let lua = median(rounds.iter().map(|r| r.lua).collect());
        // Ratios per round, then their median: load that drifts between rounds cancels.
        let ratio = median(rounds.iter().map(|r| r.on / r.lua).collect());
        let overhead = median(rounds.iter().map(|r| r.on / r.off).collect());
        report.metric(&format!("{name}_carmina_s"), on);
        report.metric(&format!("{name}_carmina_unmetered_s"), off);
        report.metric(&format!("{name}_lua_s"), lua);
        report.metric(&format!("{name}_ratio"), ratio);
        report.metric(&format!("{name}_metering_overhead"), overhead - 1.0);
        report.metric(&format!("{name}_instructions"), instrs as f64);
        let compiled = median(rounds.iter().map(|r| r.compiled).collect());
        let compiled_ratio = median(rounds.iter().map(|r| r.compiled / r.lua).collect());
        report.metric(&format!("{name}_compiled_s"), compiled);
        report.metric(&format!("{name}_compiled_ratio"), compiled_ratio);
        report.metric(
            &format!("{name}_compiled_speedup"),
            median(rounds.iter().map(|r| r.on / r.compiled).collect()),
        );
        report.metric(&format!("{name}_jit_compile_s"), jit_compile);
        let compiled_overhead =
            median(rounds.iter().map(|r| r.compiled / r.compiled_off).collect());
        report.metric(
            &format!("{name}_compiled_metering_overhead"),
            compiled_overhead - 1.0,
        );
        compiled_overheads.push(compiled_overhead);
        compiled_ratios.push(compiled_ratio);
        let luajit_s: Vec<(f64, f64)> = rounds
            .iter()
            .filter_map(|r| r.luajit.map(|j| (j, r.lua)))
            .collect();
        if luajit_s.len() == rounds.len() {
            report.metric(
                &format!("{name}_luajit_s"),
                median(luajit_s.iter().map(|p| p.0).collect()),
            );
            report.metric(
                &format!("{name}_luajit_ratio"),
                median(luajit_s.iter().map(|p| p.0 / p.1).collect()),
            );
        }
        overheads.push(overhead);
        total_instrs += instrs;
        total_time += on;
        let mut row = std::collections::BTreeMap::new();
        row.insert("kernel".to_string(), name.into());
        row.insert("n".to_string(), n.into());
        row.insert("checksum".to_string(), sum.into());
        row.insert("carmina_s".to_string(), on.into());
        row.insert("carmina_unmetered_s".to_string(), off.into());
        row.insert("lua_s".to_string(), lua.into());
        row.insert("compiled_s".to_string(), compiled.into());
        row.insert("instructions".to_string(), instrs.into());
        report.table.push(row);
    }
    let geo = overheads.iter().map(|x| x.ln()).sum::<f64>() / overheads.len() as f64;
    report.metric("metering_overhead", geo.exp() - 1.0);
    let geo_c =
        compiled_overheads.iter().map(|x| x.ln()).sum::<f64>() / compiled_overheads.len() as f64;
    report.metric("compiled_metering_overhead", geo_c.exp() - 1.0);
    report.metric(
        "compiled_ratio_max",
        compiled_ratios.iter().copied().fold(0.0, f64::max),
    );
    report.metric("instructions_per_s", total_instrs as f64 / total_time);

    let src = big_source(if quick { 1 << 20 } else { 2 << 20 });
    let opts = CompileOptions {
        limits: Limits {
            max_source_bytes: 64 << 20,
            max_tokens: 64_000_000,
            ..Limits::default()
        },
        resolver: &NoIncludes,
        defines: Vec::new(),
        std: Default::default(),
    };
    let mut err = None;
    let t = median_time(if quick { 1 } else { 3 }, || {
        if let Err(e) = psaltria::compile("big.c", &src, &opts) {
            err = Some(e.to_string());
        }
    });
    if let Some(e) = err {
        bail!("compiling the generated source: {e}");
    }
    report.metric("compile_source_mb", src.len() as f64 / 1e6);
    report.metric("compile_mb_per_s", src.len() as f64 / 1e6 / t.as_secs_f64());
    report.notes.push(format!(
        "Lua: {LUA}; Carmina: in-process Instance::call of main"
    ));
    report.notes.push(
        "both timed in CPU time (Lua: os.clock(); Carmina: the thread's schedstat run time, \
         wall clock where unavailable)"
            .to_string(),
    );
    Ok(report)
}
