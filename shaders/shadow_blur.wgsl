// The separable Gaussian blur of the shadow mask (seed D7, pass 3): a full-screen triangle, one
// direction per pass (horizontal into the scratch target, vertical back into the mask). Each of the
// mask's four channels (one per shadower) has its own weights; taps whose weight is zero for every
// channel are skipped. A depth-aware channel also weights each tap by how close its eye distance is
// to the centre's, so shadow does not bleed across depth edges (specus/src/render/passes/blur.rs).

const MAX_TAPS: u32 = 31u;

struct BlurUniforms {
    // weights[k][c]: the weight of channel c at offset k - 15 texels.
    weights: array<vec4<f32>, MAX_TAPS>,
    // xy: the step in texels (1, 0) or (0, 1); z: the largest half-width of any channel.
    direction: vec4<i32>,
    // Channel c blurs depth-aware when depth_aware[c] != 0; w of `range`: the relative depth
    // tolerance.
    depth_aware: vec4<u32>,
    range: vec4<f32>,
};

@group(0) @binding(0) var<uniform> blur: BlurUniforms;
@group(0) @binding(1) var source: texture_2d<f32>;
@group(0) @binding(2) var depth: texture_2d<f32>;

@vertex
fn vs_fullscreen(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let x = f32(i32(i & 1u) * 4 - 1);
    let y = f32(i32(i >> 1u) * 4 - 1);
    return vec4<f32>(x, y, 0.0, 1.0);
}

@fragment
fn fs_blur(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(source));
    let centre = vec2<i32>(pos.xy);
    let d0 = textureLoad(depth, centre, 0).r;
    let half = blur.direction.z;
    var sum = vec4<f32>(0.0);
    var total = vec4<f32>(0.0);
    for (var k = -half; k <= half; k = k + 1) {
        let at = clamp(centre + blur.direction.xy * k, vec2<i32>(0), size - vec2<i32>(1));
        var w = blur.weights[u32(k + 15)];
        let d = textureLoad(depth, at, 0).r;
        let near = abs(d - d0) <= blur.range.w * max(d0, 1e-6);
        for (var c = 0u; c < 4u; c = c + 1u) {
            if blur.depth_aware[c] != 0u && !near {
                w[c] = 0.0;
            }
        }
        sum += w * textureLoad(source, at, 0);
        total += w;
    }
    // Channels without weights (no gradient shadower) pass through.
    let passthrough = textureLoad(source, centre, 0);
    return select(passthrough, sum / max(total, vec4<f32>(1e-12)), total > vec4<f32>(0.0));
}
