//! The preliminary analysis of the machine (seed 4.1.7, second pass, step 1): plain numbers about the
//! host and GPU turned into the vector of maximum spendable resources per frame.
//!
//! The Nucleus knows nothing of wgpu: the renderer fills [`GpuLimits`] from its adapter (limits and an
//! estimate of the memory it may use) and hands it over; [`MachineProbe::host`] reads what the standard
//! library and `/proc/meminfo` tell about the CPU and RAM.
//!
//! The rules of [`MachineProbe::budget`] are deliberately simple and documented so they can be tuned
//! from measurements (the time base's statistics, seed R2):
//! - triangles: GPU throughput estimate — 2 million per frame per GiB of GPU memory, clamped to
//!   [200 000, 20 000 000]; 300 000 on software rendering (no GPU limits given);
//! - texture bytes: half the GPU memory (the rest is geometry and targets), at most the largest buffer;
//!   without a GPU, an eighth of the RAM, at most 1 GiB;
//! - Carmina instructions per tick: 2 million per core at the 50 Hz time base, leaving one core to the
//!   renderer;
//! - audio channels: 32 per core, at most 256.

use super::cost::CostVector;

/// What the renderer reports about its GPU adapter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct GpuLimits {
    /// Memory the renderer may use on the GPU, in bytes (an estimate: wgpu does not report it).
    pub memory_bytes: u64,
    /// Largest buffer the adapter accepts (`wgpu::Limits::max_buffer_size`).
    pub max_buffer_bytes: u64,
    /// Largest 2D texture side (`max_texture_dimension_2d`).
    pub max_texture_dimension_2d: u32,
    /// Whether the adapter is a software rasteriser (e.g. lavapipe).
    pub software: bool,
}

/// The machine, as plain numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MachineProbe {
    pub cpu_cores: u32,
    /// Physical memory, in bytes (0 when unknown).
    pub ram_bytes: u64,
    pub gpu: Option<GpuLimits>,
}

const GIB: u64 = 1 << 30;

impl MachineProbe {
    /// The host's CPU cores (`available_parallelism`) and RAM (`/proc/meminfo` where there is one), no
    /// GPU (the renderer adds it with [`Self::with_gpu`]).
    pub fn host() -> MachineProbe {
        let cpu_cores = std::thread::available_parallelism()
            .map(|n| u32::try_from(n.get()).unwrap_or(u32::MAX))
            .unwrap_or(1);
        let ram_bytes = std::fs::read_to_string("/proc/meminfo")
            .ok()
            .and_then(|s| parse_meminfo_total(&s))
            .unwrap_or(0);
        MachineProbe {
            cpu_cores,
            ram_bytes,
            gpu: None,
        }
    }

    pub fn with_gpu(self, gpu: GpuLimits) -> MachineProbe {
        MachineProbe {
            gpu: Some(gpu),
            ..self
        }
    }

    /// The maximum resource vector per frame (see the module doc for the rules).
    pub fn budget(&self) -> CostVector {
        let cores = u64::from(self.cpu_cores.max(1));
        let ram = if self.ram_bytes == 0 {
            2 * GIB
        } else {
            self.ram_bytes
        };
        let (triangles, texture) = match self.gpu {
            Some(g) if !g.software && g.memory_bytes > 0 => {
                let tri = (g.memory_bytes / GIB)
                    .saturating_mul(2_000_000)
                    .clamp(200_000, 20_000_000);
                let mut tex = g.memory_bytes / 2;
                if g.max_buffer_bytes > 0 {
                    tex = tex.min(g.max_buffer_bytes);
                }
                (tri, tex)
            }
            Some(g) => {
                let mut tex = (ram / 8).min(GIB);
                if g.max_buffer_bytes > 0 {
                    tex = tex.min(g.max_buffer_bytes);
                }
                (300_000, tex)
            }
            None => (300_000, (ram / 8).min(GIB)),
        };
        let instructions = cores.saturating_sub(1).max(1).saturating_mul(2_000_000);
        let audio = cores.saturating_mul(32).min(256);
        CostVector::new(triangles, texture, instructions, audio)
    }
}

/// `MemTotal` of a `/proc/meminfo` text, in bytes.
pub fn parse_meminfo_total(text: &str) -> Option<u64> {
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let mut words = line.split_whitespace().skip(1);
    let n: u64 = words.next()?.parse().ok()?;
    let unit = match words.next() {
        Some("kB") | Some("KB") => 1024,
        Some("MB") => 1024 * 1024,
        None | Some("B") => 1,
        Some(_) => return None,
    };
    n.checked_mul(unit)
}
