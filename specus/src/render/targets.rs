//! Off-screen render targets (MSAA colour, resolve, depth) and the read-back of a frame.

use super::RenderError;
use super::pipeline::{COLOR_FORMAT, DEPTH_FORMAT};

/// The attachments of one frame size and sample count, plus the read-back buffer.
#[derive(Debug)]
pub(crate) struct Targets {
    pub width: u32,
    pub height: u32,
    /// The multisampled colour attachment; `None` at 1x (then `resolve` is rendered into).
    pub msaa_view: Option<wgpu::TextureView>,
    pub resolve: wgpu::Texture,
    pub resolve_view: wgpu::TextureView,
    pub depth_view: wgpu::TextureView,
    pub readback: wgpu::Buffer,
    /// Bytes per row in `readback`, padded to `COPY_BYTES_PER_ROW_ALIGNMENT`.
    pub padded_row: u32,
}

fn texture(
    device: &wgpu::Device,
    label: &str,
    (width, height): (u32, u32),
    samples: u32,
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: samples,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

impl Targets {
    pub fn new(device: &wgpu::Device, width: u32, height: u32, samples: u32) -> Targets {
        let size = (width, height);
        let attach = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let msaa_view = (samples > 1).then(|| {
            texture(
                device,
                "specus msaa colour",
                size,
                samples,
                COLOR_FORMAT,
                attach,
            )
            .create_view(&Default::default())
        });
        let resolve = texture(
            device,
            "specus colour",
            size,
            1,
            COLOR_FORMAT,
            // Sampled too: a view texture's target is bound to the materials that show it.
            attach | wgpu::TextureUsages::COPY_SRC | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let resolve_view = resolve.create_view(&Default::default());
        let depth_view = texture(device, "specus depth", size, samples, DEPTH_FORMAT, attach)
            .create_view(&Default::default());
        let padded_row = (width * 4).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("specus readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Targets {
            width,
            height,
            msaa_view,
            resolve,
            resolve_view,
            depth_view,
            readback,
            padded_row,
        }
    }

    /// The colour attachment: render into the MSAA texture and resolve, or straight into `resolve`.
    pub fn color_attachment(&self, clear: wgpu::Color) -> wgpu::RenderPassColorAttachment<'_> {
        let (view, resolve_target) = match &self.msaa_view {
            Some(msaa) => (msaa, Some(&self.resolve_view)),
            None => (&self.resolve_view, None),
        };
        wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(clear),
                // The MSAA samples are not needed after the resolve.
                store: if self.msaa_view.is_some() {
                    wgpu::StoreOp::Discard
                } else {
                    wgpu::StoreOp::Store
                },
            },
        }
    }

    /// Records the copy of the resolved image into the read-back buffer.
    pub fn encode_copy(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.copy_texture_to_buffer(
            self.resolve.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d {
                width: self.width,
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
    }

    /// Maps the read-back buffer (after the copy was submitted) and strips the row padding.
    pub fn read(&self, device: &wgpu::Device) -> Result<Vec<u8>, RenderError> {
        map_for_reading(device, &self.readback)?;
        let row = (self.width * 4) as usize;
        let mut out = Vec::with_capacity(row * self.height as usize);
        {
            let view = self
                .readback
                .get_mapped_range(..)
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            for y in 0..self.height as usize {
                let start = y * self.padded_row as usize;
                out.extend_from_slice(&view[start..start + row]);
            }
        }
        self.readback.unmap();
        Ok(out)
    }
}

/// Maps `buffer` for reading once the GPU is done with it (waiting for the device).
pub(crate) fn map_for_reading(
    device: &wgpu::Device,
    buffer: &wgpu::Buffer,
) -> Result<(), RenderError> {
    let (tx, rx) = std::sync::mpsc::channel();
    buffer.map_async(wgpu::MapMode::Read, .., move |r| {
        let _ = tx.send(r);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    rx.recv()
        .map_err(|e| RenderError::Readback(e.to_string()))?
        .map_err(|e| RenderError::Readback(e.to_string()))
}
