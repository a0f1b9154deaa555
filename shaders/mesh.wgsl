// Specus mesh shader: camera-relative positions, per-pixel Lambert + Blinn-Phong lighting in linear
// space from directional, point and spot lights, the seed's texture apply modes (G5), fog per
// instance, and alpha for blended materials. Vertex colours disable lighting (G8). Instances read
// their model matrices from a storage buffer at instance_index.

const MAX_LIGHTS: u32 = 8u;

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
};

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
};

struct Instance {
    // Object -> camera-relative world (computed in f64 on the CPU).
    model: mat4x4<f32>,
    // Inverse transpose of the model's linear part, in a mat4 for layout simplicity.
    normal: mat4x4<f32>,
    // x: the primitives have vertex colours; y: fog mode (0 none, 1 linear, 2 exp, 3 exp2);
    // z: which lights light it (bit i: lights[i]); w: which ambient lights (bit i: ambients[i]) —
    // a light lights the subtree of the group it is attached to.
    flags: vec4<u32>,
    // x: fog start (linear) or density (exp, exp2); y: fog end (linear).
    fog: vec4<f32>,
    // rgb: fog colour.
    fog_color: vec4<f32>,
};

@group(0) @binding(0) var<uniform> frame: FrameUniforms;
@group(0) @binding(1) var projector_tex: texture_2d<f32>;
@group(0) @binding(2) var projector_sampler: sampler;
@group(1) @binding(0) var<uniform> material: Material;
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
    @location(4) @interpolate(flat) instance: u32,
};

@vertex
fn vs_main(in: VertexIn, @builtin(instance_index) instance: u32) -> VertexOut {
    let inst = instances[instance];
    let rel = inst.model * vec4<f32>(in.position, 1.0);
    var out: VertexOut;
    out.clip = frame.view_proj * rel;
    out.rel_pos = rel.xyz;
    out.normal = (inst.normal * vec4<f32>(in.normal, 0.0)).xyz;
    out.uv = in.uv;
    out.color = in.color;
    out.instance = instance;
    return out;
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
fn illuminate(rel_pos: vec3<f32>, normal_in: vec3<f32>, front: bool, lights: u32, ambients: u32) -> vec3<f32> {
    var n = normalize(normal_in);
    if !front {
        n = -n;
    }
    let v = normalize(-rel_pos);
    var ambient = vec3<f32>(0.0);
    for (var i = 0u; i < min(frame.counts.y, MAX_LIGHTS); i = i + 1u) {
        if ((ambients >> i) & 1u) != 0u {
            ambient += frame.ambients[i].rgb;
        }
    }
    var rgb = material.emissive.rgb + material.ambient.rgb * ambient;
    let count = min(frame.counts.x, MAX_LIGHTS);
    for (var i = 0u; i < count; i = i + 1u) {
        if ((lights >> i) & 1u) == 0u {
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
        var lit = material.diffuse.rgb * ndl;
        if ndl > 0.0 && material.specular.w > 0.0 {
            let h = normalize(l + v);
            let spec = pow(max(dot(n, h), 0.0), material.specular.w);
            lit += material.specular.rgb * spec;
        }
        rgb += lit * light.color.rgb * scale;
    }
    return rgb;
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
// Every layer is sampled (uniform control flow); only the first `layers` count.
fn combined_texture(uv: vec2<f32>, layers: u32) -> vec4<f32> {
    var s: array<vec4<f32>, 8>;
    s[0] = textureSample(tex0, tex_sampler, uv);
    s[1] = textureSample(tex1, tex_sampler, uv);
    s[2] = textureSample(tex2, tex_sampler, uv);
    s[3] = textureSample(tex3, tex_sampler, uv);
    s[4] = textureSample(tex4, tex_sampler, uv);
    s[5] = textureSample(tex5, tex_sampler, uv);
    s[6] = textureSample(tex6, tex_sampler, uv);
    s[7] = textureSample(tex7, tex_sampler, uv);
    var t = s[0];
    if layers == 2u {
        t = apply_texture(material.combine.x, s[1], t);
    } else if layers > 2u {
        // Three to eight layers modulate, whatever the combination says (seed listing A.1).
        t = t * s[1];
    }
    for (var k = 2u; k < min(layers, 8u); k = k + 1u) {
        t = t * s[k];
    }
    return t;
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

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    // Sampled unconditionally (uniform control flow); a 1x1 white texture stands in for absent
    // layers. The textures are Rgba8UnormSrgb, so the samples are already linear.
    let t = combined_texture(in.uv, material.flags.y);
    var ill: vec4<f32>;
    let inst = instances[in.instance];
    if inst.flags.x != 0u {
        ill = in.color;
    } else {
        ill = vec4<f32>(
            illuminate(in.rel_pos, in.normal, front, inst.flags.z, inst.flags.w),
            material.diffuse.a,
        );
    }
    ill = saturate(ill);
    var c = ill;
    if material.flags.y >= 3u {
        // Three to eight layers: everything modulates, the light too (seed listing A.1).
        c = t * ill;
    } else if material.flags.y != 0u {
        c = apply_texture(material.flags.x, t, ill);
    }
    if material.flags.z != 0u && c.a < material.emissive.w {
        discard;
    }
    // The projected texture (a slide projector): where the point is inside the projector's frustum,
    // C = apply(mode, T, C). Sampled at level 0 so that it may sit in non-uniform control flow.
    if ((inst.flags.y >> 8u) & 1u) != 0u && frame.projector_mode.y != 0u {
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
    let f = fog_factor(inst.flags.y & 0xffu, inst.fog, length(in.rel_pos));
    let rgb = mix(inst.fog_color.rgb, c.rgb, f);
    // The target is Rgba8UnormSrgb: the hardware encodes linear -> sRGB on store, and blends in
    // linear. Opaque and masked surfaces write alpha 1 (texture and material alpha act only through
    // the apply modes, as with blending disabled in the fixed-function pipeline); blended ones write
    // their alpha for the blend pipeline (src * a + dst * (1 - a)).
    var alpha = 1.0;
    if material.flags.w != 0u {
        alpha = c.a;
    }
    return vec4<f32>(rgb, alpha);
}
