//! GPU time of a frame's passes, from timestamps the GPU writes between them
//! (`wgpu::Features::TIMESTAMP_QUERY_INSIDE_ENCODERS`), for the benchmarks: what the frame costs the
//! GPU itself, apart from the latency of submitting and waiting that a wall clock adds.
//!
//! Off unless asked for ([`Renderer::enable_gpu_timer`](super::Renderer::enable_gpu_timer)), and
//! only on adapters that have the feature; reading the times waits for the frame.

use super::RenderError;

/// The stages a frame's timestamps close, in the order they are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GpuStage {
    /// The shadowers' depth maps.
    ShadowMaps,
    /// The gradient shadowers' window-sized mask and its blur (and, in a frame with live view
    /// textures, those views, drawn in their own submissions before it).
    ShadowMask,
    /// The main pass (with the overlays).
    Main,
    /// The debug inset and the copy of the frame to the read-back buffer.
    Finish,
}

/// Milliseconds of GPU time per stage of the last timed frame (a stage the frame did not run: 0).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct GpuTimes {
    pub shadow_maps_ms: f64,
    pub shadow_mask_ms: f64,
    pub main_ms: f64,
    pub finish_ms: f64,
}

impl GpuTimes {
    /// From the frame's first timestamp to its last.
    pub fn total_ms(&self) -> f64 {
        self.shadow_maps_ms + self.shadow_mask_ms + self.main_ms + self.finish_ms
    }
}

/// At most this many timestamps a frame: its start and one per stage.
const SLOTS: u32 = 8;

#[derive(Debug)]
pub(crate) struct GpuTimer {
    set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    read: wgpu::Buffer,
    /// The stage each timestamp after the first closes.
    stages: Vec<GpuStage>,
    /// Nanoseconds per timestamp tick.
    period: f64,
}

impl GpuTimer {
    /// A timer, or `None` where the device cannot write timestamps inside encoders.
    pub(crate) fn new(device: &wgpu::Device, queue: &wgpu::Queue) -> Option<GpuTimer> {
        if !device
            .features()
            .contains(wgpu::Features::TIMESTAMP_QUERY_INSIDE_ENCODERS)
        {
            return None;
        }
        let bytes = u64::from(SLOTS) * 8;
        let buffer = |label, usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: bytes,
                usage,
                mapped_at_creation: false,
            })
        };
        Some(GpuTimer {
            set: device.create_query_set(&wgpu::QuerySetDescriptor {
                label: Some("specus frame timestamps"),
                ty: wgpu::QueryType::Timestamp,
                count: SLOTS,
            }),
            resolve: buffer(
                "specus timestamps resolved",
                wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
            ),
            read: buffer(
                "specus timestamps read",
                wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            ),
            stages: Vec::new(),
            period: f64::from(queue.get_timestamp_period()),
        })
    }

    /// The frame's first timestamp.
    pub(crate) fn start(&mut self, encoder: &mut wgpu::CommandEncoder) {
        self.stages.clear();
        encoder.write_timestamp(&self.set, 0);
    }

    /// Closes `stage`: the GPU time since the previous timestamp is its.
    pub(crate) fn mark(&mut self, encoder: &mut wgpu::CommandEncoder, stage: GpuStage) {
        let slot = self.stages.len() as u32 + 1;
        if slot < SLOTS {
            encoder.write_timestamp(&self.set, slot);
            self.stages.push(stage);
        }
    }

    /// Resolves the frame's timestamps into the buffer [`read`](Self::read) maps (the last
    /// command of the frame).
    pub(crate) fn resolve(&self, encoder: &mut wgpu::CommandEncoder) {
        let n = self.stages.len() as u32 + 1;
        encoder.resolve_query_set(&self.set, 0..n, &self.resolve, 0);
        encoder.copy_buffer_to_buffer(&self.resolve, 0, &self.read, 0, u64::from(n) * 8);
    }

    /// Waits for the frame and returns its stages' times.
    pub(crate) fn read(&self, device: &wgpu::Device) -> Result<GpuTimes, RenderError> {
        super::targets::map_for_reading(device, &self.read)?;
        let ticks: Vec<u64> = {
            let view = self
                .read
                .get_mapped_range(..)
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            bytemuck::cast_slice::<u8, u64>(&view[..(self.stages.len() + 1) * 8]).to_vec()
        };
        self.read.unmap();
        let mut t = GpuTimes::default();
        for (k, stage) in self.stages.iter().enumerate() {
            let ms = ticks[k + 1].saturating_sub(ticks[k]) as f64 * self.period / 1e6;
            match stage {
                GpuStage::ShadowMaps => t.shadow_maps_ms += ms,
                GpuStage::ShadowMask => t.shadow_mask_ms += ms,
                GpuStage::Main => t.main_ms += ms,
                GpuStage::Finish => t.finish_ms += ms,
            }
        }
        Ok(t)
    }
}
