//! The headless GPU context: instance, adapter, device and queue, with no surface.

use std::fmt;

/// Why no GPU context could be created.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    #[error(
        "no GPU adapter found; on Debian install mesa-vulkan-drivers for the software Vulkan driver \
         (lavapipe) ({0})"
    )]
    NoAdapter(String),
    #[error("the GPU adapter {adapter} refused to create a device: {reason}")]
    RequestDevice { adapter: String, reason: String },
    /// The adapter lacks a capability the renderer needs (wgpu's GL backend on some drivers cannot
    /// render to 32-bit float targets).
    #[error(
        "the GPU adapter {adapter} cannot {missing}; use a Vulkan, Metal or DX12 adapter (on Debian \
         without a GPU: install mesa-vulkan-drivers for lavapipe)"
    )]
    Unsupported { adapter: String, missing: String },
}

/// The texture formats the renderer draws into, with what it needs of each.
const TARGET_FORMATS: [(wgpu::TextureFormat, wgpu::TextureUsages, &str); 3] = [
    (
        wgpu::TextureFormat::R32Float,
        wgpu::TextureUsages::RENDER_ATTACHMENT,
        "render to R32Float (the shadow mask's depth)",
    ),
    (
        wgpu::TextureFormat::Depth32Float,
        wgpu::TextureUsages::RENDER_ATTACHMENT,
        "render to Depth32Float (depth and shadow maps)",
    ),
    (
        wgpu::TextureFormat::Rgba8UnormSrgb,
        wgpu::TextureUsages::RENDER_ATTACHMENT,
        "render to Rgba8UnormSrgb (frames)",
    ),
];

/// What of [`TARGET_FORMATS`] an adapter with these format features lacks, in words (empty: all
/// there).
fn missing_capabilities(
    features: impl Fn(wgpu::TextureFormat) -> wgpu::TextureFormatFeatures,
) -> Vec<&'static str> {
    TARGET_FORMATS
        .iter()
        .filter(|(format, usage, _)| !features(*format).allowed_usages.contains(*usage))
        .map(|(_, _, what)| *what)
        .collect()
}

/// The device the renderer asks of `adapter` (the headless [`Gpu`] and the viewer's window alike):
/// where the adapter has them, line rasterisation of polygons (the wireframe overlay), first
/// instances in indirect draws (the passes' multi-draws), and timestamps between passes (the
/// benchmarks' GPU times); the adapter's texture size limits.
pub fn device_descriptor(adapter: &wgpu::Adapter) -> wgpu::DeviceDescriptor<'static> {
    wgpu::DeviceDescriptor {
        label: Some("specus"),
        required_features: adapter.features()
            & (wgpu::Features::POLYGON_MODE_LINE
                | wgpu::Features::INDIRECT_FIRST_INSTANCE
                | wgpu::Features::TIMESTAMP_QUERY
                | wgpu::Features::TIMESTAMP_QUERY_INSIDE_ENCODERS),
        required_limits: wgpu::Limits::default().using_resolution(adapter.limits()),
        experimental_features: wgpu::ExperimentalFeatures::disabled(),
        memory_hints: wgpu::MemoryHints::Performance,
        trace: wgpu::Trace::Off,
    }
}

/// What adapter a [`Gpu`] runs on.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AdapterSummary {
    pub name: String,
    /// e.g. "Vulkan".
    pub backend: String,
    /// e.g. "Cpu" for lavapipe, "DiscreteGpu".
    pub device_type: String,
    pub driver: String,
}

impl fmt::Display for AdapterSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} ({}, {}, {})",
            self.name, self.backend, self.device_type, self.driver
        )
    }
}

/// A wgpu device and queue with no surface, for off-screen rendering.
#[derive(Debug)]
pub struct Gpu {
    pub instance: wgpu::Instance,
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
}

impl Gpu {
    /// Creates a headless context on the best adapter available, falling back to a software one.
    /// Honours `WGPU_BACKEND` and friends. Never panics when there is no adapter.
    pub fn headless() -> Result<Gpu, GpuError> {
        pollster::block_on(Self::headless_async())
    }

    /// The async form of [`headless`](Self::headless).
    pub async fn headless_async() -> Result<Gpu, GpuError> {
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let mut options = wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::from_env()
                .unwrap_or(wgpu::PowerPreference::HighPerformance),
            force_fallback_adapter: false,
            compatible_surface: None,
            apply_limit_buckets: false,
        };
        let adapter = match instance.request_adapter(&options).await {
            Ok(a) => a,
            Err(first) => {
                options.force_fallback_adapter = true;
                instance
                    .request_adapter(&options)
                    .await
                    .map_err(|e| GpuError::NoAdapter(format!("{first}; fallback: {e}")))?
            }
        };
        let missing = missing_capabilities(|f| adapter.get_texture_format_features(f));
        if !missing.is_empty() {
            return Err(GpuError::Unsupported {
                adapter: AdapterSummary::of(adapter.get_info()).to_string(),
                missing: missing.join(", "),
            });
        }
        let (device, queue) = adapter
            .request_device(&device_descriptor(&adapter))
            .await
            .map_err(|e| GpuError::RequestDevice {
                adapter: adapter.get_info().name,
                reason: e.to_string(),
            })?;
        Ok(Gpu {
            instance,
            adapter,
            device,
            queue,
        })
    }

    /// The adapter's name, backend and device type.
    pub fn adapter_info(&self) -> AdapterSummary {
        AdapterSummary::of(self.adapter.get_info())
    }
}

impl AdapterSummary {
    fn of(info: wgpu::AdapterInfo) -> AdapterSummary {
        AdapterSummary {
            name: info.name,
            backend: format!("{:?}", info.backend),
            device_type: format!("{:?}", info.device_type),
            driver: format!("{} {}", info.driver, info.driver_info)
                .trim()
                .to_owned(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_adapter_message_says_what_to_install() {
        let msg = GpuError::NoAdapter("none".into()).to_string();
        assert!(
            msg.starts_with("no GPU adapter found; on Debian install mesa-vulkan-drivers"),
            "{msg}"
        );
    }

    #[test]
    fn an_adapter_that_cannot_render_to_r32float_is_refused_with_what_it_lacks() {
        let all = |_| wgpu::TextureFormatFeatures {
            allowed_usages: wgpu::TextureUsages::all(),
            flags: wgpu::TextureFormatFeatureFlags::empty(),
        };
        assert!(missing_capabilities(all).is_empty());
        // As wgpu's GL backend reports R32Float on drivers without float render targets.
        let no_float = |f| wgpu::TextureFormatFeatures {
            allowed_usages: if f == wgpu::TextureFormat::R32Float {
                wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST
            } else {
                wgpu::TextureUsages::all()
            },
            flags: wgpu::TextureFormatFeatureFlags::empty(),
        };
        let missing = missing_capabilities(no_float);
        assert_eq!(missing, ["render to R32Float (the shadow mask's depth)"]);
        let msg = GpuError::Unsupported {
            adapter: "llvmpipe (Gl, Cpu, )".into(),
            missing: missing.join(", "),
        }
        .to_string();
        assert!(
            msg.starts_with("the GPU adapter llvmpipe (Gl, Cpu, ) cannot render to R32Float")
                && msg.contains("mesa-vulkan-drivers"),
            "{msg}"
        );
    }
}
