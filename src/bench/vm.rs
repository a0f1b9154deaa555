//! `ultraport bench vm`: the Psaltria VM against Lua 5.4 (`lua5.4`) on the same algorithms.
//!
//! The programs live in `bench/vm/` (`<kernel>.c` and `<kernel>.lua`, same algorithm, same printed
//! checksum, which is verified). Carmina runs in process: compiled once, then `Instance::call` of
//! `main` is timed in thread CPU time (the clock Lua's `os.clock()` reads). Lua runs as a
//! subprocess that times its kernel with `os.clock()` and prints the time, so process start-up is
//! excluded. All timings are medians (7 runs, quick 3, after a warm-up); metered and unmetered
//! runs are interleaved so that a change in machine load affects both alike.
//!
//! Metrics: `<kernel>_carmina_s`, `<kernel>_lua_s`, `<kernel>_ratio` (Carmina / Lua, metering on),
//! `<kernel>_carmina_unmetered_s`, `<kernel>_metering_overhead` (on / off − 1) and
//! `metering_overhead` (geometric mean over the kernels), `<kernel>_instructions` and
//! `instructions_per_s` (IR instructions per second, metering on, all kernels), and
//! `compile_mb_per_s` (compiling a generated source of more than 1 MB).

use std::process::Command;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use psaltria::{CompileOptions, Instance, Limits, NoHost, NoIncludes, Program};

use super::{Report, median_time};

/// (name, Carmina source, Lua source, full size, quick size).
const KERNELS: &[(&str, &str, &str, u32, u32)] = &[
    (
        "fib30",
        include_str!("../../bench/vm/fib.c"),
        include_str!("../../bench/vm/fib.lua"),
        30,
        24,
    ),
    (
        "loop",
        include_str!("../../bench/vm/loop.c"),
        include_str!("../../bench/vm/loop.lua"),
        2000,
        500,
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
        100_000,
        10_000,
    ),
    (
        "strings",
        include_str!("../../bench/vm/strings.c"),
        include_str!("../../bench/vm/strings.lua"),
        300,
        30,
    ),
];

const LUA: &str = "lua5.4";

fn limits(metered: bool) -> Limits {
    Limits {
        // `u64::MAX` selects the unmetered dispatch loop.
        instructions_per_call: if metered { 1 << 40 } else { u64::MAX },
        memory_bytes: 16 << 20,
        ..Limits::default()
    }
}

fn compile(name: &str, src: &str, n: u32) -> Result<Program> {
    let opts = CompileOptions {
        limits: limits(true),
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

/// One timed run of `main` in a fresh instance (creation not timed): time, output, instructions.
fn run_once(prog: &Arc<Program>, metered: bool) -> Result<(f64, String, u64)> {
    let mut inst =
        Instance::new(Arc::clone(prog), limits(metered)).map_err(|e| anyhow::anyhow!("{e}"))?;
    let clock = Clock::start();
    inst.call(&mut NoHost, "main", &[])
        .map_err(|e| anyhow::anyhow!("carmina: {e}"))?;
    let t = clock.elapsed_s();
    Ok((t, inst.take_output(), inst.last_call_instructions()))
}

/// Median times of `main` metered and unmetered, runs interleaved (on, off, on, off...) after
/// one warm-up of each, so that drifting machine load hits both alike; the metered output and
/// instruction count, and the unmetered output.
#[allow(clippy::type_complexity)]
fn run_carmina(prog: &Arc<Program>, reps: usize) -> Result<((f64, f64), String, String, u64)> {
    let (mut on, mut off) = (Vec::new(), Vec::new());
    let (mut out, mut out_off, mut instrs) = (String::new(), String::new(), 0);
    for k in 0..=reps.max(1) {
        let (t_on, o, n) = run_once(prog, true)?;
        let (t_off, o2, _) = run_once(prog, false)?;
        if k > 0 {
            on.push(t_on);
            off.push(t_off);
        }
        (out, out_off, instrs) = (o, o2, n);
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    Ok(((median(&mut on), median(&mut off)), out, out_off, instrs))
}

/// Median kernel time reported by Lua itself, and its checksum line.
fn run_lua(name: &str, src: &str, n: u32, reps: usize) -> Result<(f64, String)> {
    let dir = std::env::temp_dir().join(format!("ultraport-bench-vm-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let path = dir.join(format!("{name}.lua"));
    std::fs::write(&path, src)?;
    let mut times = Vec::new();
    let mut checksum = String::new();
    for _ in 0..reps.max(1) + 1 {
        let out = Command::new(LUA)
            .arg(&path)
            .arg(n.to_string())
            .output()
            .with_context(|| format!("running `{LUA}`"))?;
        if !out.status.success() {
            bail!(
                "{LUA} {name}.lua failed: {}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
        let text = String::from_utf8_lossy(&out.stdout).into_owned();
        let mut lines = text.lines();
        checksum = lines.next().unwrap_or_default().trim().to_string();
        let t: f64 = lines
            .next()
            .and_then(|l| l.trim().parse().ok())
            .with_context(|| format!("{name}.lua printed no time: {text}"))?;
        times.push(t);
    }
    let _ = std::fs::remove_dir_all(&dir);
    times.remove(0); // warm-up
    times.sort_by(f64::total_cmp);
    Ok((times[times.len() / 2], checksum))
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
    let reps = if quick { 3 } else { 7 };
    let mut overheads = Vec::new();
    let mut total_instrs = 0u64;
    let mut total_time = 0.0;
    for &(name, c_src, lua_src, full, small) in KERNELS {
        let n = if quick { small } else { full };
        let prog = Arc::new(compile(name, c_src, n)?);
        let ((on, off), out, out_off, instrs) = run_carmina(&prog, reps)?;
        let (lua, lua_sum) = run_lua(name, lua_src, n, reps)?;
        let sum = out.trim();
        if sum != lua_sum || out_off.trim() != sum {
            bail!("{name}: Carmina printed `{sum}`, Lua printed `{lua_sum}`");
        }
        report.metric(&format!("{name}_carmina_s"), on);
        report.metric(&format!("{name}_carmina_unmetered_s"), off);
        report.metric(&format!("{name}_lua_s"), lua);
        report.metric(&format!("{name}_ratio"), on / lua);
        report.metric(&format!("{name}_metering_overhead"), on / off - 1.0);
        report.metric(&format!("{name}_instructions"), instrs as f64);
        overheads.push(on / off);
        total_instrs += instrs;
        total_time += on;
        let mut row = std::collections::BTreeMap::new();
        row.insert("kernel".to_string(), name.into());
        row.insert("n".to_string(), n.into());
        row.insert("checksum".to_string(), sum.into());
        row.insert("carmina_s".to_string(), on.into());
        row.insert("carmina_unmetered_s".to_string(), off.into());
        row.insert("lua_s".to_string(), lua.into());
        row.insert("instructions".to_string(), instrs.into());
        report.table.push(row);
    }
    let geo = overheads.iter().map(|x| x.ln()).sum::<f64>() / overheads.len() as f64;
    report.metric("metering_overhead", geo.exp() - 1.0);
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
