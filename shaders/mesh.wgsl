// Specus mesh shader: camera-relative positions, per-pixel Lambert + Blinn-Phong lighting in linear
// space from directional, point and spot lights, the seed's texture apply modes (G5), fog per
// instance, and alpha for blended materials. Vertex colours disable lighting (G8). Instances read
// their model matrices from a storage buffer at instance_index.

const MAX_LIGHTS: u32 = 8u;
const MAX_SHADOWERS: u32 = 4u;
const SHADOW_SIMPLE: u32 = 0u;
const SHADOW_PCF: u32 = 1u;
const SHADOW_GRADIENT: u32 = 2u;
// A shadower with nothing to shadow this frame.
const SHADOW_NONE: u32 = 3u;

// One shadower's light frustum and parameters (specus/src/render/shadow/gpu.rs: ShadowerGpu).
struct Shadower {
    // Camera-relative world -> the light's clip space (depth 0 near .. 1 far).
    clip: mat4x4<f32>,
    // x: the light slot it shadows; y: filter (0 simple, 1 PCF, 2 gradient); z: PCF radius;
    // w: map size in texels.
    mode: vec4<u32>,
    // x: depth bias (m), y: slope bias (texels), z: normal bias (texels), w: texel size (m, or
    // m per m of distance along the axis for a perspective light).
    bias: vec4<f32>,
    // xyz: unit direction the light travels; w: 0 orthographic, 1 perspective.
    light: vec4<f32>,
    // xyz: camera-relative light position (perspective).
    position: vec4<f32>,
    // x: gradient clamp, y: gradient scale bias, z: fuzzy width (seed D6); w: near (m).
    gradient: vec4<f32>,
    // x: far (m); y, z: the camera-axis distances between which it applies (a cascade's slice).
    range: vec4<f32>,
};

struct Light {
    // xyz: camera-relative position (point, spot); w: kind (0 directional, 1 point, 2 spot).
    position: vec4<f32>,
    // xyz: unit direction from the light towards the scene (directional, spot); w: cos(cutoff).
    direction: vec4<f32>,
    // rgb: linear colour; w: spot exponent.
    color: vec4<f32>,
    // x, y, z: constant, linear, quadratic attenuation.
    attenuation: vec4<f32>,
};

struct FrameUniforms {
    // Camera-relative world -> clip (reversed Z).
    view_proj: mat4x4<f32>,
    // rgb of each ambient light.
    ambients: array<vec4<f32>, MAX_LIGHTS>,
    // x: number of directional, point and spot lights in use; y: of ambient lights.
    counts: vec4<u32>,
    lights: array<Light, MAX_LIGHTS>,
    // Camera-relative world -> the projector's clip space (reversed Z).
    projector: mat4x4<f32>,
    // x: the projector's apply mode; y: 1 when a projector with a texture is active.
    projector_mode: vec4<u32>,
    shadowers: array<Shadower, MAX_SHADOWERS>,
    // x: shadowers in use; y: 1 when the shadow mask holds this view's gradient visibility.
    shadow: vec4<u32>,
    // xyz: the camera's unit view direction.
    view_dir: vec4<f32>,
    // x: the lighters whose SH transfer is ready (bit per slot); y, z: the light slots whose direct
    // term lighter 0, 1 replaces by SH (specus/src/render/sh_lighting.rs).
    sh: vec4<u32>,
    // Each lighter's light vector: rgb per coefficient, MAX_SH_COEFFS per lighter.
    sh_light: array<vec4<f32>, 128>,
};

const MAX_SH_COEFFS: u32 = 64u;

struct Material {
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    // rgb: specular colour, w: shininess.
    specular: vec4<f32>,
    // rgb: emissive colour, w: alpha cutoff (when flags.z is set).
    emissive: vec4<f32>,
    // x: apply mode (0 Replace, 1 Modulate, 2 Hard Add, 3 Soft Add, 4 Decal), y: texture layers (0..8),
    // z: alpha-masked (glTF MASK: fragments with alpha below emissive.w are discarded),
    // w: blended (the fragment's alpha is output; otherwise 1).
    flags: vec4<u32>,
    // x: how layer 1 combines with layer 0 (1 Modulate, 2 Hard Add, 3 Soft Add, 4 Decal).
    combine: vec4<u32>,
    // Surface maps (their textures in slots 7, 6, 5; the metallic-roughness map's in 4, see
    // metal_rough): x a normal map, y an emissive map, z an
    // occlusion map (1 when present); w: vertex colours multiply the lit colour (glTF COLOR_0)
    // instead of replacing lighting.
    maps: vec4<u32>,
    // x: the normal map's XY scale; y: the occlusion map's strength.
    map_params: vec4<f32>,
    // x: 1 with a metallic-roughness map (slot 4); y, z: its metallic and roughness factors.
    metal_rough: vec4<f32>,
    // The UVs texture slot k samples (glTF texCoord and KHR_texture_transform): rows 2k and 2k+1
    // of a 2x3 affine transform in xyz, the UV set (0 or 1) in w of row 2k.
    uv: array<vec4<f32>, 16>,
};

struct Instance {
    // Object -> camera-relative world (computed in f64 on the CPU).
    model: mat4x4<f32>,
    // Inverse transpose of the model's linear part, in a mat4 for layout simplicity.
    normal: mat4x4<f32>,
    // x: the primitives have vertex colours in bit 0, the material table slot above; y: fog mode (0 none, 1 linear, 2 exp, 3 exp2) in bits
    // 0..8, bit 8 projected onto, bits 16..20 the shadowers whose subtree it is in;
    // z: which lights light it (bit i: lights[i]); w: which ambient lights (bit i: ambients[i]) —
    // a light lights the subtree of the group it is attached to.
    flags: vec4<u32>,
    // x: fog start (linear) or density (exp, exp2); y: fog end (linear).
    fog: vec4<f32>,
    // rgb: fog colour.
    fog_color: vec4<f32>,
    // x: the first float of its SH coefficients; y: coefficients per transfer vector (0: not lit
    // by SH); z: its lighter's slot; w: transfer vectors per vertex (1, or 3: red, green, blue).
    sh: vec4<u32>,
};

@group(0) @binding(0) var<uniform> frame: FrameUniforms;
@group(0) @binding(1) var projector_tex: texture_2d<f32>;
@group(0) @binding(2) var projector_sampler: sampler;
// The shadowers' depth maps (Depth32Float; unused slots hold a 1x1 map), their comparison sampler
// and the window-sized shadow mask (channel s: shadower s's blurred gradient visibility).
@group(0) @binding(3) var shadow_map0: texture_depth_2d;
@group(0) @binding(4) var shadow_map1: texture_depth_2d;
@group(0) @binding(5) var shadow_map2: texture_depth_2d;
@group(0) @binding(6) var shadow_map3: texture_depth_2d;
@group(0) @binding(7) var shadow_compare: sampler_comparison;
@group(0) @binding(8) var shadow_mask: texture_2d<f32>;
@group(1) @binding(2) var tex_sampler: sampler;
// Texture layers 0..8 (seed G6); absent layers are bound to a white texture and not used.
@group(1) @binding(1) var tex0: texture_2d<f32>;
@group(1) @binding(3) var tex1: texture_2d<f32>;
@group(1) @binding(4) var tex2: texture_2d<f32>;
@group(1) @binding(5) var tex3: texture_2d<f32>;
@group(1) @binding(6) var tex4: texture_2d<f32>;
@group(1) @binding(7) var tex5: texture_2d<f32>;
@group(1) @binding(8) var tex6: texture_2d<f32>;
@group(1) @binding(9) var tex7: texture_2d<f32>;
@group(2) @binding(0) var<storage, read> instances: array<Instance>;
// The lighters' per-vertex transfer vectors (seed H6).
@group(2) @binding(1) var<storage, read> sh_coefficients: array<f32>;
// The material table (specus/src/render/material_table.rs): each instance's material at the slot in
// bits 1.. of its flags.x; a fragment entry point sets `material_slot` from its instance first.
@group(2) @binding(2) var<storage, read> materials: array<Material>;
var<private> material_slot: u32;
// The derivatives of the fragment's UVs (xy set 0, zw set 1), taken at the top of a fragment entry
// point, in uniform control flow and before anything reads the material table: texture slots sample
// with them (`slot_sample`), so that no derivative is taken under a branch on a material's values,
// which vary with the instance (the table's reads need not reach the helper invocations that
// implicit derivatives would take their neighbours from).
var<private> uv_dx: vec4<f32>;
var<private> uv_dy: vec4<f32>;

// Sets what a fragment entry point reads of its instance before anything else: its material slot
// and its UVs' derivatives.
fn begin_fragment(in: VertexOut) {
    uv_dx = dpdx(in.uv);
    uv_dy = dpdy(in.uv);
    material_slot = instances[in.instance].flags.x >> 1u;
}

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) color: vec4<f32>,
    // MikkTSpace tangent (xyz) and the bitangent's sign (w); zero without a normal map.
    @location(4) tangent: vec4<f32>,
    // The second UV set (glTF TEXCOORD_1; zero when the primitives have none).
    @location(5) uv1: vec2<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    // Camera-relative position: the eye is at the origin.
    @location(0) rel_pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    // xy: UV set 0, zw: UV set 1.
    @location(2) uv: vec4<f32>,
    @location(3) color: vec4<f32>,
    @location(4) @interpolate(flat) instance: u32,
    // rgb: the SH-lit irradiance of the lighter's lights (transfer . light vector, clamped at 0);
    // w: 1 when lit by SH.
    @location(5) sh: vec4<f32>,
    // The tangent in camera-relative world space (xyz) and the bitangent's sign (w).
    @location(6) tangent: vec4<f32>,
};

// The SH relighting of vertex `v` of an instance (seed H1): the dot product of its transfer vector
// with its lighter's light vector, per colour channel; w 0 when the instance is not SH-lit or its
// lighter's transfer is not ready.
fn sh_irradiance(inst: Instance, v: u32) -> vec4<f32> {
    let count = min(inst.sh.y, MAX_SH_COEFFS);
    let slot = min(inst.sh.z, 1u);
    if count == 0u || ((frame.sh.x >> slot) & 1u) == 0u {
        return vec4<f32>(0.0);
    }
    let light = slot * MAX_SH_COEFFS;
    var acc = vec3<f32>(0.0);
    if inst.sh.w == 3u {
        // A transfer vector per colour channel (interreflection: bounced light takes the colour
        // of the surfaces it comes off).
        let base = inst.sh.x + v * 3u * count;
        for (var i = 0u; i < count; i = i + 1u) {
            let l = frame.sh_light[light + i].rgb;
            acc += vec3<f32>(
                sh_coefficients[base + i] * l.r,
                sh_coefficients[base + count + i] * l.g,
                sh_coefficients[base + 2u * count + i] * l.b,
            );
        }
    } else {
        let base = inst.sh.x + v * count;
        for (var i = 0u; i < count; i = i + 1u) {
            acc += sh_coefficients[base + i] * frame.sh_light[light + i].rgb;
        }
    }
    return vec4<f32>(max(acc, vec3<f32>(0.0)), 1.0);
}

@vertex
fn vs_main(
    in: VertexIn,
    @builtin(instance_index) instance: u32,
    @builtin(vertex_index) vertex: u32,
) -> VertexOut {
    let inst = instances[instance];
    let rel = inst.model * vec4<f32>(in.position, 1.0);
    var out: VertexOut;
    out.clip = frame.view_proj * rel;
    out.rel_pos = rel.xyz;
    out.normal = (inst.normal * vec4<f32>(in.normal, 0.0)).xyz;
    out.uv = vec4<f32>(in.uv, in.uv1);
    out.color = in.color;
    out.instance = instance;
    out.sh = sh_irradiance(inst, vertex);
    out.tangent = vec4<f32>((inst.model * vec4<f32>(in.tangent.xyz, 0.0)).xyz, in.tangent.w);
    return out;
}

// The shadow depth pass of opaque casters: only the position, nothing for a fragment stage.
@vertex
fn vs_depth(@location(0) position: vec3<f32>, @builtin(instance_index) instance: u32) -> @builtin(position) vec4<f32> {
    return frame.view_proj * (instances[instance].model * vec4<f32>(position, 1.0));
}

// The light's scale at a point (fixed-function): attenuation 1 / (kc + kl d + kq d^2) for point and
// spot lights, times the spot factor max(-L.D, 0)^exponent inside the cone (-L.D >= cos cutoff) and 0
// outside; 1 for directional lights. `l` is the unit vector from the point towards the light.
fn light_scale(light: Light, d: f32, l: vec3<f32>) -> f32 {
    let kind = u32(light.position.w);
    if kind == 0u {
        return 1.0;
    }
    let k = light.attenuation.xyz;
    var scale = 1.0 / max(k.x + k.y * d + k.z * d * d, 1e-30);
    if kind == 2u {
        let cos_angle = dot(-l, normalize(light.direction.xyz));
        if cos_angle < light.direction.w {
            return 0.0;
        }
        scale *= pow(max(cos_angle, 0.0), light.color.w);
    }
    return scale;
}

// Phong lighting (seed G9): emissive + ambient + sum over lights of (Lambert diffuse + Blinn-Phong
// specular) times the light's attenuation and spot factor. Two-sided: back faces light with the
// flipped normal.
// `specular`: rgb the specular colour, w the shininess (the material's, or its metallic-roughness
// map's at this fragment).
fn illuminate(rel_pos: vec3<f32>, n: vec3<f32>, lights: u32, ambients: u32, shadow: array<f32, MAX_LIGHTS>, sh: vec4<f32>, sh_lights: u32, emissive: vec3<f32>, occlusion: f32, specular: vec4<f32>) -> vec3<f32> {
    let v = normalize(-rel_pos);
    var ambient = vec3<f32>(0.0);
    for (var i = 0u; i < min(frame.counts.y, MAX_LIGHTS); i = i + 1u) {
        if ((ambients >> i) & 1u) != 0u {
            ambient += frame.ambients[i].rgb;
        }
    }
    var rgb = emissive + materials[material_slot].ambient.rgb * ambient * occlusion;
    let count = min(frame.counts.x, MAX_LIGHTS);
    for (var i = 0u; i < count; i = i + 1u) {
        if ((lights >> i) & 1u) == 0u || ((sh_lights >> i) & 1u) != 0u {
            continue;
        }
        let light = frame.lights[i];
        var l = -normalize(light.direction.xyz);
        var d = 0.0;
        if u32(light.position.w) != 0u {
            let to_light = light.position.xyz - rel_pos;
            d = length(to_light);
            l = to_light / max(d, 1e-30);
        }
        let scale = light_scale(light, d, l);
        let ndl = max(dot(n, l), 0.0);
        var lit = materials[material_slot].diffuse.rgb * ndl;
        if ndl > 0.0 && specular.w > 0.0 {
            let h = normalize(l + v);
            let spec = pow(max(dot(n, h), 0.0), specular.w);
            lit += specular.rgb * spec;
        }
        rgb += lit * light.color.rgb * (scale * shadow[i]);
    }
    // The lights a lighter replaces: diffuse times the SH irradiance (which holds their shadows).
    rgb += materials[material_slot].diffuse.rgb * sh.rgb;
    return rgb;
}

// The light slots whose direct term the SH irradiance replaces at this fragment.
fn sh_replaced(lighter: u32, sh: vec4<f32>) -> u32 {
    if sh.w < 0.5 {
        return 0u;
    }
    return select(frame.sh.y, frame.sh.z, lighter == 1u);
}

// The seed's apply modes (G5), on all four channels as the seed's pixel shaders compute them on
// float4 (listing A.1); the CPU reference is ermes::texenv.
fn apply_texture(mode: u32, t: vec4<f32>, ill: vec4<f32>) -> vec4<f32> {
    switch mode {
        case 0u: { return t; }
        case 1u: { return t * ill; }
        case 2u: { return saturate(t + ill); }
        case 3u: { return (vec4<f32>(1.0) - ill) * t + ill; }
        case 4u: { return (1.0 - t.a) * ill + t.a * t; }
        default: { return ill; }
    }
}

// The material's texture layers combined (seed G6): two layers as T = T0 (+) T1 with the material's
// combination (the apply-mode equations with T0 in the role of Ill and T1 of Tex: Modulate T0*T1,
// Hard Add saturate(T0+T1), Soft Add (1-T0)*T1+T0, Decal (1-T1.a)*T0+T1.a*T1); three to eight as
// the product T0*T1*...*Tn.
// Only the material's layers are sampled: the count is the material's uniform, so the branches
// stay in uniform control flow (and an untextured surface samples nothing, which matters on a
// software rasteriser, where each sample costs its derivatives and filtering).
fn combined_texture(uvs: vec4<f32>) -> vec4<f32> {
    let layers = materials[material_slot].flags.y;
    if layers == 0u {
        return vec4<f32>(1.0);
    }
    var t = slot_sample(tex0, uvs, 0u);
    if layers == 1u {
        return t;
    }
    let s1 = slot_sample(tex1, uvs, 1u);
    if layers == 2u {
        return apply_texture(materials[material_slot].combine.x, s1, t);
    }
    // Three to eight layers modulate, whatever the combination says (seed listing A.1).
    t = t * s1 * slot_sample(tex2, uvs, 2u);
    if layers > 3u {
        t = t * slot_sample(tex3, uvs, 3u);
    }
    if layers > 4u {
        t = t * slot_sample(tex4, uvs, 4u);
    }
    if layers > 5u {
        t = t * slot_sample(tex5, uvs, 5u);
    }
    if layers > 6u {
        t = t * slot_sample(tex6, uvs, 6u);
    }
    if layers > 7u {
        t = t * slot_sample(tex7, uvs, 7u);
    }
    return t;
}

// Texture slot k's texel at `uvs` (xy set 0, zw set 1): its UV set through its affine transform,
// sampled with the transformed derivatives of `begin_fragment` (the transform's linear part applied
// to them: the derivatives of the transformed UVs).
fn slot_sample(t: texture_2d<f32>, uvs: vec4<f32>, k: u32) -> vec4<f32> {
    let r0 = materials[material_slot].uv[2u * k];
    let r1 = materials[material_slot].uv[2u * k + 1u];
    let set1 = r0.w > 0.5;
    let p = vec3<f32>(select(uvs.xy, uvs.zw, set1), 1.0);
    let dx = select(uv_dx.xy, uv_dx.zw, set1);
    let dy = select(uv_dy.xy, uv_dy.zw, set1);
    return textureSampleGrad(
        t,
        tex_sampler,
        vec2<f32>(dot(r0.xyz, p), dot(r1.xyz, p)),
        vec2<f32>(dot(r0.xy, dx), dot(r1.xy, dx)),
        vec2<f32>(dot(r0.xy, dy), dot(r1.xy, dy)),
    );
}

// The fog factor f at eye distance z (1: clear, 0: only fog), clamped to [0, 1]: linear
// (end - z) / (end - start), exp e^(-density z), exp2 e^(-(density z)^2).
fn fog_factor(mode: u32, params: vec4<f32>, z: f32) -> f32 {
    switch mode {
        case 1u: { return saturate((params.y - z) / (params.y - params.x)); }
        case 2u: { return saturate(exp(-params.x * z)); }
        case 3u: {
            let t = params.x * z;
            return saturate(exp(-t * t));
        }
        default: { return 1.0; }
    }
}

// Shadower i's depth map: texel `t` (nearest), or the hardware comparison `z <= map` bilinearly
// blended at `uv` (level 0, so it may sit in non-uniform control flow).
fn shadow_load(i: u32, t: vec2<i32>) -> f32 {
    switch i {
        case 0u: { return textureLoad(shadow_map0, t, 0); }
        case 1u: { return textureLoad(shadow_map1, t, 0); }
        case 2u: { return textureLoad(shadow_map2, t, 0); }
        default: { return textureLoad(shadow_map3, t, 0); }
    }
}

fn shadow_compare_at(i: u32, uv: vec2<f32>, z: f32) -> f32 {
    switch i {
        case 0u: { return textureSampleCompareLevel(shadow_map0, shadow_compare, uv, z); }
        case 1u: { return textureSampleCompareLevel(shadow_map1, shadow_compare, uv, z); }
        case 2u: { return textureSampleCompareLevel(shadow_map2, shadow_compare, uv, z); }
        default: { return textureSampleCompareLevel(shadow_map3, shadow_compare, uv, z); }
    }
}

// Shadower.light.w: how the map projects (specus/src/render/shadow/gpu.rs: PROJECTION_*).
const PROJECTION_ORTHOGRAPHIC: f32 = 0.0;
const PROJECTION_PERSPECTIVE: f32 = 1.0;
const PROJECTION_WARPED: f32 = 2.0;
const PROJECTION_CUBE: f32 = 3.0;

// A map depth (0..1) in metres from the light along its axis (`w`: the point's clip w).
fn shadow_metres(s: Shadower, d: f32, w: f32) -> f32 {
    let near = s.gradient.w;
    let far = s.range.x;
    if s.light.w == PROJECTION_ORTHOGRAPHIC {
        return near + d * (far - near);
    }
    if s.light.w == PROJECTION_WARPED {
        return d * w * near;
    }
    return near * far / (far - d * (far - near));
}

// Where a camera-relative point falls in a shadower's map: `uv` in the whole map, the depth `z`
// to compare, the clip `w`, the texel rectangle of its face (`lo`, `size`², the whole map but for a
// point light's cube face) and the uv step of one texel. `inside` is false outside the map.
struct MapPoint {
    uv: vec2<f32>,
    z: f32,
    w: f32,
    lo: vec2<i32>,
    size: i32,
    step: vec2<f32>,
    inside: bool,
};

// A point light's cube face k (0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z) for light-to-point vector v, with
// its axis and up vector (specus/src/render/shadow/cube.rs: FACES).
fn cube_face(v: vec3<f32>) -> u32 {
    let a = abs(v);
    if a.x >= a.y && a.x >= a.z {
        return select(1u, 0u, v.x >= 0.0);
    }
    if a.y >= a.z {
        return select(3u, 2u, v.y >= 0.0);
    }
    return select(5u, 4u, v.z >= 0.0);
}

fn cube_axis(k: u32) -> vec3<f32> {
    let sgn = select(-1.0, 1.0, (k & 1u) == 0u);
    switch k / 2u {
        case 0u: { return vec3<f32>(sgn, 0.0, 0.0); }
        case 1u: { return vec3<f32>(0.0, sgn, 0.0); }
        default: { return vec3<f32>(0.0, 0.0, sgn); }
    }
}

fn cube_up(k: u32) -> vec3<f32> {
    return select(vec3<f32>(0.0, 0.0, 1.0), vec3<f32>(0.0, 1.0, 0.0), k >= 4u);
}

fn map_point(s: Shadower, p: vec3<f32>) -> MapPoint {
    var m: MapPoint;
    let size = i32(s.mode.w);
    m.size = size;
    m.lo = vec2<i32>(0);
    m.step = vec2<f32>(1.0 / f32(size));
    var ndc: vec3<f32>;
    if s.light.w == PROJECTION_CUBE {
        // A perspective face of 2 atan(1 / c) (90 degrees and a guard band), in a 3x2 atlas.
        let v = p - s.position.xyz;
        let k = cube_face(v);
        let f = cube_axis(k);
        let side = normalize(cross(f, cube_up(k)));
        let up = cross(side, f);
        let ma = max(dot(v, f), 1e-30);
        let c = s.range.w;
        let near = s.gradient.w;
        let far = s.range.x;
        ndc = vec3<f32>(c * dot(v, side) / ma, c * dot(v, up) / ma, far * (ma - near) / ((far - near) * ma));
        m.w = ma;
        let face = vec2<f32>(f32(k % 3u), f32(k / 3u));
        let uv = vec2<f32>(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
        m.uv = (face + uv) / vec2<f32>(3.0, 2.0);
        m.lo = vec2<i32>(face) * size;
        m.step = vec2<f32>(1.0 / (3.0 * f32(size)), 1.0 / (2.0 * f32(size)));
    } else {
        let clip = s.clip * vec4<f32>(p, 1.0);
        if clip.w <= 0.0 {
            m.inside = false;
            return m;
        }
        ndc = clip.xyz / clip.w;
        m.w = clip.w;
        m.uv = vec2<f32>(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
    }
    m.inside = abs(ndc.x) <= 1.0 && abs(ndc.y) <= 1.0 && ndc.z >= 0.0;
    // Beyond the far plane (behind every caster) the point still compares against the map.
    m.z = min(ndc.z, 1.0);
    return m;
}

// Texel `t` of shadower i's map, clamped to the face at `lo` of `size`² texels.
fn shadow_texel(i: u32, t: vec2<i32>, lo: vec2<i32>, size: i32) -> f32 {
    return shadow_load(i, clamp(t, lo, lo + vec2<i32>(size - 1)));
}

// The visibility (0 shadowed .. 1 lit) of shadower i's light at camera-relative point `p` with unit
// normal `n`: the point is offset by the biases, projected into the light's map and compared by the
// shadower's filter. Outside the map, or in front of every caster, a point is lit.
fn shadow_visibility(i: u32, p_in: vec3<f32>, n: vec3<f32>) -> f32 {
    let s = frame.shadowers[i];
    if s.mode.y == SHADOW_NONE {
        return 1.0;
    }
    var l = -s.light.xyz;
    var texel = s.bias.w;
    var resolution = 0.0;
    if s.light.w == PROJECTION_PERSPECTIVE || s.light.w == PROJECTION_CUBE {
        let to_light = s.position.xyz - p_in;
        let d = length(to_light);
        l = to_light / max(d, 1e-30);
        var along = dot(-to_light, s.light.xyz);
        if s.light.w == PROJECTION_CUBE {
            let a = abs(to_light);
            along = max(a.x, max(a.y, a.z));
        }
        texel = s.bias.w * max(along, 1e-3);
        // The map's own resolution: a perspective depth near 1 resolves 2^-24 (f - n) along² /
        // (f n) metres; eight of those keep a surface from shadowing itself by rounding.
        let near = s.gradient.w;
        let far = s.range.x;
        resolution = 8.0 * 5.9604645e-8 * along * along * (far - near) / (far * near);
    }
    // A warped map's depth is (metres along the light) / w, and w changes along its axis: across
    // one texel there, the depth of even a surface facing the light changes by texel_y metres
    // times (metres / w), which the slope bias covers too.
    var warp_slope = 0.0;
    if s.light.w == PROJECTION_WARPED {
        // Texels grow with w across the light and with w² along the warp's axis.
        let c0 = s.clip * vec4<f32>(p_in, 1.0);
        let w = max(c0.w, 1e-30);
        let texel_y = s.position.w * w * w;
        texel = max(s.bias.w * w, texel_y);
        warp_slope = texel_y * max(c0.z, 0.0) * s.gradient.w / w;
    }
    let kind = s.mode.y;
    // A PCF kernel reaches `radius` texels from the centre: its biases scale with it.
    if kind == SHADOW_PCF {
        texel = texel * f32(1u + s.mode.z);
        warp_slope = warp_slope * f32(1u + s.mode.z);
    }
    let c = clamp(abs(dot(n, l)), 1e-3, 1.0);
    let tan_t = min(sqrt(1.0 - c * c) / c, 10.0);
    var p = p_in + n * (s.bias.z * texel) + l * resolution;
    if kind != SHADOW_GRADIENT {
        p += l * (s.bias.x + s.bias.y * (texel * tan_t + warp_slope));
    }
    let m = map_point(s, p);
    if !m.inside {
        return 1.0;
    }
    let z = m.z;
    let size = m.size;
    let lo = m.lo;
    let tc = lo + vec2<i32>(floor((m.uv - vec2<f32>(lo) * m.step) / m.step));
    switch kind {
        case SHADOW_SIMPLE: {
            // Seed D3: shadowed where point depth - map depth >= 0 (the bias is in the offset).
            return select(0.0, 1.0, z - shadow_texel(i, tc, lo, size) < 0.0);
        }
        case SHADOW_PCF: {
            // The mean of (2r+1)² bilinear comparisons one texel apart, with (r+1)² of them: per
            // axis those weigh the 2r+2 texels from j0 - r (j0 the texel below the point) by
            // 1 - f, 1, ..., 1, f, and one bilinear comparison placed in each pair of texels with
            // the pair's weight reads that pair exactly (specus/src/render/shadow/pcf.rs).
            let r = i32(s.mode.z);
            let pos = m.uv / m.step - vec2<f32>(0.5);
            let j0 = floor(pos);
            let f = pos - j0;
            var sum = 0.0;
            for (var ty = 0; ty <= r; ty = ty + 1) {
                let by = select(1.0, f.y, ty == r);
                let wy = select(1.0, 1.0 - f.y, ty == 0) + by;
                let y = j0.y + f32(2 * ty - r) + 0.5 + by / wy;
                for (var tx = 0; tx <= r; tx = tx + 1) {
                    let bx = select(1.0, f.x, tx == r);
                    let wx = select(1.0, 1.0 - f.x, tx == 0) + bx;
                    let x = j0.x + f32(2 * tx - r) + 0.5 + bx / wx;
                    sum += wx * wy * shadow_compare_at(i, vec2<f32>(x, y) * m.step, z);
                }
            }
            let k = f32(2 * r + 1);
            return sum / (k * k);
        }
        default: {
            // Gradient Shadow Mapping (seed D6, appendix B.2), in metres along the light.
            let w = m.w;
            let center = shadow_metres(s, shadow_texel(i, tc, lo, size), w);
            let left = shadow_metres(s, shadow_texel(i, tc - vec2<i32>(1, 0), lo, size), w);
            let right = shadow_metres(s, shadow_texel(i, tc + vec2<i32>(1, 0), lo, size), w);
            let up = shadow_metres(s, shadow_texel(i, tc - vec2<i32>(0, 1), lo, size), w);
            let down = shadow_metres(s, shadow_texel(i, tc + vec2<i32>(0, 1), lo, size), w);
            let gradient = min(s.gradient.x, max(abs(right - left), abs(down - up)));
            let depth = shadow_metres(s, z, w);
            let delta = center + gradient * s.gradient.y - (depth - s.bias.x);
            return saturate(1.0 + delta / max(gradient * s.gradient.z, 1e-9));
        }
    }
}

// Whether shadower i applies at camera-relative point p: for a cascade, p lies in its slice.
fn in_cascade(i: u32, p: vec3<f32>) -> bool {
    let z = dot(p, frame.view_dir.xyz);
    let r = frame.shadowers[i].range;
    return z >= r.y && z < r.z;
}

// The visibility of every light slot at a fragment: the product over the shadowers of its subtree
// that shadow that light. With `use_mask`, gradient shadowers read the blurred shadow mask at pixel
// `pix` instead of the map.
fn light_visibility(flags: vec4<u32>, p: vec3<f32>, n: vec3<f32>, pix: vec2<f32>, use_mask: bool) -> array<f32, MAX_LIGHTS> {
    var vis: array<f32, MAX_LIGHTS>;
    for (var k = 0u; k < MAX_LIGHTS; k = k + 1u) {
        vis[k] = 1.0;
    }
    let mine = (flags.y >> 16u) & 0xfu;
    if mine == 0u {
        return vis;
    }
    var mask = vec4<f32>(1.0);
    if use_mask {
        mask = textureLoad(shadow_mask, vec2<i32>(pix), 0);
    }
    for (var i = 0u; i < min(frame.shadow.x, MAX_SHADOWERS); i = i + 1u) {
        if ((mine >> i) & 1u) == 0u || !in_cascade(i, p) {
            continue;
        }
        let s = frame.shadowers[i];
        var v: f32;
        if use_mask && s.mode.y == SHADOW_GRADIENT {
            v = mask[i];
        } else {
            v = shadow_visibility(i, p, n);
        }
        let slot = min(s.mode.x, MAX_LIGHTS - 1u);
        vis[slot] = vis[slot] * v;
    }
    return vis;
}

// The shading normal: the interpolated one, flipped on back faces (two-sided lighting). Lines and
// points sent without normals have zero ones: they are lit as a surface facing the viewer (the eye
// is the origin of the camera-relative `rel_pos`).
fn shading_normal(normal_in: vec3<f32>, front: bool, rel_pos: vec3<f32>) -> vec3<f32> {
    if dot(normal_in, normal_in) < 1e-20 {
        return normalize(-rel_pos);
    }
    let n = normalize(normal_in);
    return select(-n, n, front);
}

// The normal map's normal at a fragment: the map's tangent-space normal (XY scaled by the material's
// normal scale) in the frame of the interpolated MikkTSpace tangent, bitangent and normal `n`
// (the tangent re-orthogonalised against `n`). Where there is no tangent (no UV gradient, or no
// map), `n` itself.
fn mapped_normal(n: vec3<f32>, tangent: vec4<f32>, texel: vec3<f32>, front: bool) -> vec3<f32> {
    let t_raw = tangent.xyz - n * dot(n, tangent.xyz);
    if materials[material_slot].maps.x == 0u || dot(t_raw, t_raw) < 1e-12 {
        return n;
    }
    let t0 = normalize(t_raw);
    // Seen from behind, the surface's frame is mirrored with its normal.
    let sign = select(-1.0, 1.0, tangent.w >= 0.0) * select(-1.0, 1.0, front);
    let b0 = cross(n, t0) * sign;
    // The tangent frame of the UVs the map samples (slot 7's transform A uv + c): the directions in
    // which u' and v' grow are the columns of [t0 b0] A^-1. A singular transform keeps the frame.
    let a = materials[material_slot].uv[14u].xy;
    let d = materials[material_slot].uv[15u].xy;
    let det = a.x * d.y - a.y * d.x;
    var t = t0;
    var b = b0;
    if abs(det) > 1e-12 {
        let orientation = select(-1.0, 1.0, det > 0.0);
        t = normalize((d.y * t0 - d.x * b0) * orientation);
        b = normalize((a.x * b0 - a.y * t0) * orientation);
    }
    var m = texel * 2.0 - 1.0;
    m = vec3<f32>(m.xy * materials[material_slot].map_params.x, m.z);
    return normalize(t * m.x + b * m.y + n * m.z);
}

// The Phong specular colour and shininess of a metallic-roughness texel (roughness in green,
// metalness in blue, times the material's factors), by the importer's formula for the factors
// (tabularium/src/import/materials[material_slot].rs).
fn metallic_roughness_specular(texel: vec4<f32>) -> vec4<f32> {
    let r = clamp(materials[material_slot].metal_rough.z * texel.g, 0.0, 1.0);
    let m = clamp(materials[material_slot].metal_rough.y * texel.b, 0.0, 1.0);
    let a = max(r * r, 0.03);
    let s = (1.0 - r) * (1.0 - r) * (0.04 + 0.46 * m);
    return vec4<f32>(vec3<f32>(s), clamp(2.0 / (a * a) - 2.0, 1.0, 512.0));
}

// The surface's lit and textured colour at a fragment, before the projector and fog; its alpha is
// what an alpha mask tests.
fn surface(in: VertexOut, front: bool) -> vec4<f32> {
    // Sampled first (uniform control flow); only the material's layers are sampled.
    let t = combined_texture(in.uv);
    // The surface maps, each sampled only when the material has it (a branch on the material's
    // uniforms keeps control flow uniform).
    var normal_texel = vec3<f32>(0.5, 0.5, 1.0);
    if materials[material_slot].maps.x != 0u {
        normal_texel = slot_sample(tex7, in.uv, 7u).rgb;
    }
    var emissive = materials[material_slot].emissive.rgb;
    if materials[material_slot].maps.y != 0u {
        emissive = emissive * slot_sample(tex6, in.uv, 6u).rgb;
    }
    var occlusion = 1.0;
    if materials[material_slot].maps.z != 0u {
        let ao = slot_sample(tex5, in.uv, 5u).r;
        occlusion = 1.0 + materials[material_slot].map_params.y * (ao - 1.0);
    }
    var specular = materials[material_slot].specular;
    if materials[material_slot].metal_rough.x != 0.0 {
        specular = metallic_roughness_specular(slot_sample(tex4, in.uv, 4u));
    }
    var ill: vec4<f32>;
    // Single fields of the instance, not the whole struct (its matrices are the vertex shader's):
    // a fragment loads what it uses.
    let flags = instances[in.instance].flags;
    if (flags.x & 1u) != 0u && materials[material_slot].maps.w == 0u {
        ill = in.color;
    } else {
        let geometric = shading_normal(in.normal, front, in.rel_pos);
        let n = mapped_normal(geometric, in.tangent, normal_texel, front);
        // Shadows are tested with the geometric normal (biases are set for it).
        let vis = light_visibility(flags, in.rel_pos, geometric, in.clip.xy, frame.shadow.y != 0u);
        let lighter = instances[in.instance].sh.z;
        ill = vec4<f32>(
            illuminate(
                in.rel_pos, n, flags.z, flags.w, vis, in.sh, sh_replaced(lighter, in.sh), emissive,
                occlusion, specular,
            ),
            materials[material_slot].diffuse.a,
        );
        if (flags.x & 1u) != 0u {
            // Lit vertex colours (glTF COLOR_0) multiply the lit colour and its alpha.
            ill = ill * in.color;
        }
    }
    ill = saturate(ill);
    var c = ill;
    if materials[material_slot].flags.y >= 3u {
        // Three to eight layers: everything modulates, the light too (seed listing A.1).
        c = t * ill;
    } else if materials[material_slot].flags.y != 0u {
        c = apply_texture(materials[material_slot].flags.x, t, ill);
    }
    return c;
}

// The fragment's output from its surface colour `c`: the projected texture, fog, and the alpha the
// blend pipeline uses.
fn finish(in: VertexOut, c_in: vec4<f32>) -> vec4<f32> {
    var c = c_in;
    let flags = instances[in.instance].flags;
    // The projected texture (a slide projector): where the point is inside the projector's frustum,
    // C = apply(mode, T, C). Sampled at level 0 so that it may sit in non-uniform control flow.
    if ((flags.y >> 8u) & 1u) != 0u && frame.projector_mode.y != 0u {
        let p = frame.projector * vec4<f32>(in.rel_pos, 1.0);
        if p.w > 0.0 {
            let ndc = p.xyz / p.w;
            if abs(ndc.x) <= 1.0 && abs(ndc.y) <= 1.0 && ndc.z >= 0.0 && ndc.z <= 1.0 {
                let uv = vec2<f32>(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
                let tp = textureSampleLevel(projector_tex, projector_sampler, uv, 0.0);
                c = apply_texture(frame.projector_mode.x, tp, c);
            }
        }
    }
    // Fog on the camera distance (the eye is the origin of rel_pos), in linear light.
    var rgb = c.rgb;
    let fog_mode = flags.y & 0xffu;
    if fog_mode != 0u {
        let f = fog_factor(fog_mode, instances[in.instance].fog, length(in.rel_pos));
        rgb = mix(instances[in.instance].fog_color.rgb, c.rgb, f);
    }
    // The target is Rgba8UnormSrgb: the hardware encodes linear -> sRGB on store, and blends in
    // linear. Opaque and masked surfaces write alpha 1 (texture and material alpha act only through
    // the apply modes, as with blending disabled in the fixed-function pipeline); blended ones write
    // their alpha for the blend pipeline (src * a + dst * (1 - a)).
    var alpha = 1.0;
    if materials[material_slot].flags.w != 0u {
        alpha = c.a;
    }
    return vec4<f32>(rgb, alpha);
}

// Opaque and blended surfaces. No `discard` here, so the depth test can run before the shader
// (early Z: hidden fragments are never shaded, which a software rasteriser such as lavapipe only
// does for shaders that cannot discard).
@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    begin_fragment(in);
    return finish(in, surface(in, front));
}

// Alpha-masked surfaces (`AlphaMode::Mask`): fragments below the cutoff are cut out.
@fragment
fn fs_masked(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    begin_fragment(in);
    let c = surface(in, front);
    if materials[material_slot].flags.z != 0u && c.a < materials[material_slot].emissive.w {
        discard;
    }
    return finish(in, c);
}

// The alpha a fragment gets in the main pass (texture, material or vertex alpha through the apply
// modes), for the passes that only need coverage.
fn coverage_alpha(in: VertexOut) -> f32 {
    let t = combined_texture(in.uv);
    var ill = vec4<f32>(1.0, 1.0, 1.0, materials[material_slot].diffuse.a);
    if (instances[in.instance].flags.x & 1u) != 0u {
        ill = select(in.color, ill * in.color, materials[material_slot].maps.w != 0u);
    }
    ill = saturate(ill);
    var c = ill;
    if materials[material_slot].flags.y >= 3u {
        c = t * ill;
    } else if materials[material_slot].flags.y != 0u {
        c = apply_texture(materials[material_slot].flags.x, t, ill);
    }
    return c.a;
}

// The wireframe overlay (`specus/src/render/passes/overlays.rs`): every triangle edge in one
// colour, drawn over the shaded frame.
@fragment
fn fs_wire() -> @location(0) vec4<f32> {
    return vec4<f32>(0.1, 1.0, 0.3, 1.0);
}

// The shadow depth pass of alpha-masked casters: only coverage, cut out as in the main pass.
@fragment
fn fs_depth_masked(in: VertexOut) {
    begin_fragment(in);
    if coverage_alpha(in) < materials[material_slot].emissive.w {
        discard;
    }
}

struct MaskOut {
    // Channel s: shadower s's gradient visibility (1 where it does not apply).
    @location(0) visibility: vec4<f32>,
    // The eye distance, for the depth-aware blur.
    @location(1) depth: f32,
};

// The shadow mask pass (seed D7, pass 2): the viewer's pixels, each gradient shadower's visibility.
@fragment
fn fs_shadow_mask(in: VertexOut, @builtin(front_facing) front: bool) -> MaskOut {
    begin_fragment(in);
    if materials[material_slot].flags.z != 0u && coverage_alpha(in) < materials[material_slot].emissive.w {
        discard;
    }
    var out: MaskOut;
    out.visibility = vec4<f32>(1.0);
    out.depth = length(in.rel_pos);
    let mine = (instances[in.instance].flags.y >> 16u) & 0xfu;
    let n = shading_normal(in.normal, front, in.rel_pos);
    for (var i = 0u; i < min(frame.shadow.x, MAX_SHADOWERS); i = i + 1u) {
        if ((mine >> i) & 1u) != 0u && frame.shadowers[i].mode.y == SHADOW_GRADIENT && in_cascade(i, in.rel_pos) {
            out.visibility[i] = shadow_visibility(i, in.rel_pos, n);
        }
    }
    return out;
}
