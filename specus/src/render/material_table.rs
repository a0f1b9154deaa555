//! The material table: every resident material's uniforms in one storage buffer, at the slot each
//! instance names (bits 1.. of its `flags.x`, `shaders/mesh.wgsl`'s `materials`). A material's
//! bind group then holds only its textures and sampler, and is shared by every material with the
//! same ones, so that consecutive draws of materials that differ in colours alone bind nothing
//! between them and go out as one multi-draw ([`super::indirect`]).

use super::uniforms::MaterialUniforms;

/// Slots of a new table.
const FIRST_SLOTS: usize = 64;

#[derive(Debug)]
pub(crate) struct MaterialTable {
    buffer: wgpu::Buffer,
    /// The uniforms of each slot (a freed slot keeps its last ones until it is reused).
    rows: Vec<MaterialUniforms>,
    free: Vec<u32>,
    capacity: usize,
    /// Bumped when the buffer is replaced (bind groups holding it are made anew).
    pub generation: u64,
}

fn table_buffer(device: &wgpu::Device, slots: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("specus materials"),
        size: (slots * size_of::<MaterialUniforms>()) as u64,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

impl MaterialTable {
    pub fn new(device: &wgpu::Device) -> MaterialTable {
        MaterialTable {
            buffer: table_buffer(device, FIRST_SLOTS),
            rows: Vec::new(),
            free: Vec::new(),
            capacity: FIRST_SLOTS,
            generation: 0,
        }
    }

    pub fn buffer(&self) -> &wgpu::Buffer {
        &self.buffer
    }

    /// Puts `uniforms` in a free slot (the table doubles when there is none); returns the slot.
    pub fn insert(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        uniforms: MaterialUniforms,
    ) -> u32 {
        if let Some(slot) = self.free.pop() {
            self.rows[slot as usize] = uniforms;
            self.write(queue, slot as usize, 1);
            return slot;
        }
        self.rows.push(uniforms);
        let slot = self.rows.len() - 1;
        if self.rows.len() > self.capacity {
            self.capacity = (2 * self.capacity).max(self.rows.len());
            self.buffer = table_buffer(device, self.capacity);
            self.generation += 1;
            self.write(queue, 0, self.rows.len());
        } else {
            self.write(queue, slot, 1);
        }
        slot as u32
    }

    /// Frees `slot` for reuse.
    pub fn free(&mut self, slot: u32) {
        debug_assert!(!self.free.contains(&slot));
        self.free.push(slot);
    }

    fn write(&self, queue: &wgpu::Queue, first: usize, n: usize) {
        let size = size_of::<MaterialUniforms>();
        queue.write_buffer(
            &self.buffer,
            (first * size) as u64,
            bytemuck::cast_slice(&self.rows[first..first + n]),
        );
    }
}
