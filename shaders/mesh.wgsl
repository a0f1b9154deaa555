// Specus mesh shader: camera-relative positions, per-pixel Lambert + Blinn-Phong lighting in linear
// space, and the seed's texture apply modes (G5). Vertex colours disable lighting (G8).

const MAX_LIGHTS: u32 = 8u;

struct DirLight {
    // xyz: direction from the light towards the scene (world = camera-relative axes).
    direction: vec4<f32>,
    // rgb: linear colour.
    color: vec4<f32>,
};

struct FrameUniforms {
    // Camera-relative world -> clip (reversed Z).
    view_proj: mat4x4<f32>,
    // rgb: sum of the ambient lights.
    ambient: vec4<f32>,
    // x: number of directional lights in use.
    counts: vec4<u32>,
    lights: array<DirLight, MAX_LIGHTS>,
};

struct Material {
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    // rgb: specular colour, w: shininess.
    specular: vec4<f32>,
    // rgb: emissive colour, w: alpha cutoff (when flags.z is set).
    emissive: vec4<f32>,
    // x: apply mode (0 Replace, 1 Modulate, 2 Hard Add, 3 Soft Add, 4 Decal), y: has texture,
    // z: alpha-masked (glTF MASK: fragments with alpha below emissive.w are discarded).
    flags: vec4<u32>,
};

struct Draw {
    // Object -> camera-relative world (computed in f64 on the CPU).
    model: mat4x4<f32>,
    // Inverse transpose of the model's linear part, in a mat4 for layout simplicity.
    normal: mat4x4<f32>,
    // x: the primitives have vertex colours.
    flags: vec4<u32>,
};

@group(0) @binding(0) var<uniform> frame: FrameUniforms;
@group(1) @binding(0) var<uniform> material: Material;
@group(1) @binding(1) var tex: texture_2d<f32>;
@group(1) @binding(2) var tex_sampler: sampler;
@group(2) @binding(0) var<uniform> draw: Draw;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) color: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    // Camera-relative position: the eye is at the origin.
    @location(0) rel_pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) color: vec4<f32>,
};

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    let rel = draw.model * vec4<f32>(in.position, 1.0);
    var out: VertexOut;
    out.clip = frame.view_proj * rel;
    out.rel_pos = rel.xyz;
    out.normal = (draw.normal * vec4<f32>(in.normal, 0.0)).xyz;
    out.uv = in.uv;
    out.color = in.color;
    return out;
}

// Phong lighting (seed G9): emissive + ambient + sum over lights of Lambert diffuse and
// Blinn-Phong specular. Two-sided: back faces light with the flipped normal.
fn illuminate(rel_pos: vec3<f32>, normal_in: vec3<f32>, front: bool) -> vec3<f32> {
    var n = normalize(normal_in);
    if !front {
        n = -n;
    }
    let v = normalize(-rel_pos);
    var rgb = material.emissive.rgb + material.ambient.rgb * frame.ambient.rgb;
    let count = min(frame.counts.x, MAX_LIGHTS);
    for (var i = 0u; i < count; i = i + 1u) {
        let light = frame.lights[i];
        let l = -normalize(light.direction.xyz);
        let ndl = max(dot(n, l), 0.0);
        rgb += material.diffuse.rgb * light.color.rgb * ndl;
        if ndl > 0.0 && material.specular.w > 0.0 {
            let h = normalize(l + v);
            let spec = pow(max(dot(n, h), 0.0), material.specular.w);
            rgb += material.specular.rgb * light.color.rgb * spec;
        }
    }
    return rgb;
}

// The seed's apply modes (G5); alpha follows the classic texture-environment rules.
fn apply_texture(mode: u32, t: vec4<f32>, ill: vec4<f32>) -> vec4<f32> {
    switch mode {
        case 0u: { return t; }
        case 1u: { return t * ill; }
        case 2u: { return vec4<f32>(saturate(t.rgb + ill.rgb), t.a * ill.a); }
        case 3u: { return vec4<f32>((vec3<f32>(1.0) - ill.rgb) * t.rgb + ill.rgb, t.a * ill.a); }
        case 4u: { return vec4<f32>((1.0 - t.a) * ill.rgb + t.a * t.rgb, ill.a); }
        default: { return ill; }
    }
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    // Sampled unconditionally (uniform control flow); a 1x1 white texture stands in when absent.
    // The texture is Rgba8UnormSrgb, so this is already linear.
    let t = textureSample(tex, tex_sampler, in.uv);
    var ill: vec4<f32>;
    if draw.flags.x != 0u {
        ill = in.color;
    } else {
        ill = vec4<f32>(illuminate(in.rel_pos, in.normal, front), material.diffuse.a);
    }
    ill = saturate(ill);
    var c = ill;
    if material.flags.y != 0u {
        c = apply_texture(material.flags.x, t, ill);
    }
    if material.flags.z != 0u && c.a < material.emissive.w {
        discard;
    }
    // The target is Rgba8UnormSrgb: the hardware encodes linear -> sRGB on store. Every surface is
    // drawn opaque (no blending yet), so the frame's alpha is 1: texture and material alpha only act
    // through the apply modes (Decal), as with blending disabled in the fixed-function pipeline.
    return vec4<f32>(c.rgb, 1.0);
}
