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
        let desc = wgpu::DeviceDescriptor {
            label: Some("specus"),
            // Line rasterisation of polygons, for the wireframe overlay, where the adapter has it.
            required_features: adapter.features() & wgpu::Features::POLYGON_MODE_LINE,
            required_limits: wgpu::Limits::default().using_resolution(adapter.limits()),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        };
        let (device, queue) =
            adapter
                .request_device(&desc)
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
        let info = self.adapter.get_info();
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
}
