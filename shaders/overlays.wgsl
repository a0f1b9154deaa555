// The debug overlays of a frame (`specus/src/render/passes/overlays.rs`): the culler's bounding
// spheres as three great circles each, drawn in the main pass; and an inset of a shadow map or of the
// shadow mask, drawn over the resolved frame through a viewport.

struct LineUniforms {
    // Camera-relative world -> clip (reversed Z), the frame's own.
    view_proj: mat4x4<f32>,
};

@group(0) @binding(0) var<uniform> line_frame: LineUniforms;

struct SphereIn {
    // A point of the unit circles (per vertex).
    @location(0) unit: vec3<f32>,
    // xyz: camera-relative centre, w: radius (per instance).
    @location(1) sphere: vec4<f32>,
    @location(2) color: vec4<f32>,
};

struct LineOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn vs_sphere(in: SphereIn) -> LineOut {
    var out: LineOut;
    let p = in.sphere.xyz + in.unit * in.sphere.w;
    out.clip = line_frame.view_proj * vec4<f32>(p, 1.0);
    out.color = in.color;
    return out;
}

@fragment
fn fs_line(in: LineOut) -> @location(0) vec4<f32> {
    return in.color;
}

struct InsetOut {
    @builtin(position) clip: vec4<f32>,
    // 0..1 across the inset, v down.
    @location(0) uv: vec2<f32>,
};

// One triangle covering the viewport.
@vertex
fn vs_inset(@builtin(vertex_index) i: u32) -> InsetOut {
    let x = f32((i << 1u) & 2u);
    let y = f32(i & 2u);
    var out: InsetOut;
    out.clip = vec4<f32>(x * 2.0 - 1.0, 1.0 - y * 2.0, 0.0, 1.0);
    out.uv = vec2<f32>(x, y);
    return out;
}

@group(0) @binding(1) var inset_map: texture_depth_2d;
@group(0) @binding(2) var inset_mask: texture_2d<f32>;

fn texel(uv: vec2<f32>, size: vec2<u32>) -> vec2<u32> {
    return min(vec2<u32>(uv * vec2<f32>(size)), size - vec2<u32>(1u));
}

// A shadow map: depth 0 at the light's near plane shows white, the far plane dark grey (fitted maps
// put their receivers there), texels left at the cleared 1 (nothing drawn) dark blue.
@fragment
fn fs_inset_map(in: InsetOut) -> @location(0) vec4<f32> {
    let d = textureLoad(inset_map, texel(in.uv, textureDimensions(inset_map)), 0);
    if d >= 1.0 {
        return vec4<f32>(0.0, 0.0, 0.25, 1.0);
    }
    let g = 0.02 + 0.98 * (1.0 - clamp(d, 0.0, 1.0));
    return vec4<f32>(g, g, g, 1.0);
}

// The shadow mask of the first shadower: visibility 1 white, 0 black.
@fragment
fn fs_inset_mask(in: InsetOut) -> @location(0) vec4<f32> {
    let v = textureLoad(inset_mask, texel(in.uv, textureDimensions(inset_mask)), 0).r;
    return vec4<f32>(v, v, v, 1.0);
}
