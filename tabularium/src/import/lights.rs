//! `KHR_lights_punctual`: glTF's directional, point and spot lights as scene-graph lights, and the
//! sun's shadower.
//!
//! **Where the lights live.** A Specus light lights the subtree of the group it is attached to (see
//! `specus::scene::extract`), and a glTF light lights the whole scene. A light hung from its own
//! node's cellula would light only that node's subtree — usually nothing, a light node being a leaf —
//! so every light is created by the scene tabula `<legion>/Scene` and attached to its cellula, the
//! group whose subtree is the whole model. Its place is the node's frame carried into the scene
//! tabula's frame (composed in f64 through the node path, the Y-up to Z-up turn included): the light
//! sits at the node's origin and points down the node's local −Z. A node reached by several paths
//! gives one light per path, as it gives one mesh instance per path. The node tabula holding a light
//! says so in a comment.
//!
//! **The sun.** The first directional light met depth-first from the scene's roots (roots in order,
//! children in order) is the sun: it is created before the model's other lights (Specus draws the
//! first eight of a frame, and a shadower whose light is not drawn fails the frame), and a PCF
//! shadower naming it is attached to the same cellula, so the whole model casts and receives its
//! shadows. The view tabula then leaves out its default sun (it keeps its ambient sky). A scene
//! without a directional light keeps the view's default sun and has no shadower.
//!
//! **Photometry** ([`engine_light`], the one mapping): glTF gives illuminance in lux (directional)
//! or luminous intensity in candela (point, spot); the engine takes a linear colour the shader
//! multiplies by `N·L` and by the attenuation `1 / (kc + kl d + kq d²)`. With the reference
//! illuminance [`REFERENCE_LUX`] (1 lx ↦ colour 1, as glTF's sample viewer and three.js treat
//! intensity):
//! - directional: `colour = color · E / REFERENCE_LUX`, scaled down (hue kept) so that no channel
//!   exceeds 1 (beyond 1 the diffuse term only saturates);
//! - point and spot: the illuminance at distance `d` is `I / d²` lux. The engine gets `colour = color`
//!   (capped the same way) and `kc = 1, kl = 0, kq = REFERENCE_LUX / I`, i.e. `color · (I / E_ref) / d²`
//!   away from the light, capped at `color` within `sqrt(I / E_ref)` of it, where glTF's inverse
//!   square would exceed what a display shows anyway. Intensity 0 is a black light;
//! - `range` (point, spot): fixed-function attenuation has no window, so `kq` is raised where needed
//!   to `(1 / RANGE_FADE − 1) / range²`: at `range` at most [`RANGE_FADE`] of the colour is left,
//!   beyond it the light keeps fading as `1 / d²`. A range that is short for the intensity makes the
//!   light dimmer throughout;
//! - spot cone: the cutoff is `outerConeAngle` (in degrees); the exponent of `cos(angle)` makes the
//!   light fall to one half at the middle of the penumbra, `(inner + outer) / 2`
//!   (`exponent = ln ½ / ln cos((inner + outer) / 2)`): for glTF's default cone (0, π/4) that is 8.75,
//!   near glTF's smooth falloff (0.55 there), with a small step (0.05) at the cutoff.
//!
//! **Validation**: colours and intensities must be finite and ≥ 0, a range finite and > 0, cone
//! angles finite with `0 ≤ inner ≤ outer ≤ π/2` and `outer > 0`; anything else is an
//! [`ImportError`] naming `extensions.KHR_lights_punctual.lights[i].…` (JSON has no NaN: a
//! non-finite value is one that overflows f32, such as `1e39`). Every light of the extension is
//! checked, used or not.

use glam::{DMat4, DVec3};
use gltf::json::Root;
use gltf::json::extensions::scene::khr_lights_punctual::{Light, Type};
use gltf::json::validation::Checked;

use super::carmina::{f32_lit, f64_lit, text_comment};
use super::error::{Ctx, ImportError};
use super::scene::{Tree, y_up_to_z_up};

/// The illuminance (lux) that becomes an engine light colour of 1.
pub const REFERENCE_LUX: f64 = 1.0;

/// The fraction of a point or spot light's colour left at its `range`.
pub const RANGE_FADE: f64 = 1.0 / 16.0;

/// The sun's shadow map: texels on a side, and the PCF radius.
pub const SHADOW_MAP_SIZE: u32 = 2048;
pub const SHADOW_PCF_RADIUS: u32 = 1;

/// Lights the scene tabula creates at most (Specus lights a drawable with at most 64 and draws the
/// first [`RENDERED_LIGHTS`]); the rest are dropped with a note.
pub const MAX_LIGHTS: usize = 64;

/// Directional, point and spot lights Specus draws (`specus::render::MAX_LIGHTS`).
pub const RENDERED_LIGHTS: usize = 8;

/// The largest spot exponent and attenuation coefficient generated (both stay finite in f32).
const MAX_EXPONENT: f64 = 1e4;
const MAX_COEFFICIENT: f64 = 1e30;

/// A light's type with its cone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightKind {
    Directional,
    Point,
    /// Cone half-angles in radians, `0 <= inner <= outer <= π/2`.
    Spot {
        inner: f32,
        outer: f32,
    },
}

impl LightKind {
    fn word(&self) -> &'static str {
        match self {
            LightKind::Directional => "directional",
            LightKind::Point => "point",
            LightKind::Spot { .. } => "spot",
        }
    }
}

/// A checked glTF light.
#[derive(Debug, Clone, PartialEq)]
pub struct LightSpec {
    /// Its index in `extensions.KHR_lights_punctual.lights`.
    pub index: usize,
    pub name: String,
    pub kind: LightKind,
    /// Linear RGB, each >= 0.
    pub color: [f32; 3],
    /// Lux (directional) or candela (point, spot), >= 0.
    pub intensity: f32,
    /// Metres, > 0 (point and spot; ignored for directional lights).
    pub range: Option<f32>,
}

/// What the scene graph gets for a light ([`engine_light`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineLight {
    /// Linear colour, each channel 0..=1.
    pub color: [f32; 3],
    /// `kc, kl, kq` (point and spot lights; `[1, 0, 0]` for directional ones).
    pub attenuation: [f32; 3],
    /// Spot lights: the cone's half-angle in degrees, (0, 90], and the exponent of `cos(angle)`.
    pub cutoff_deg: f32,
    pub exponent: f32,
}

/// `c` scaled down, hue kept, so that no channel exceeds 1.
fn capped(c: [f64; 3]) -> [f32; 3] {
    let m = c.iter().fold(0.0f64, |a, &x| a.max(x));
    let k = if m > 1.0 { 1.0 / m } else { 1.0 };
    c.map(|x| (x * k) as f32)
}

/// The engine light of a glTF light: the photometric mapping of the module doc.
pub fn engine_light(light: &LightSpec) -> EngineLight {
    let color = light.color.map(f64::from);
    let intensity = f64::from(light.intensity);
    let off = EngineLight {
        color: [0.0; 3],
        attenuation: [1.0, 0.0, 0.0],
        cutoff_deg: 90.0,
        exponent: 0.0,
    };
    let falloff = |off: EngineLight| -> EngineLight {
        let q = REFERENCE_LUX / intensity;
        if !(q.is_finite() && q <= MAX_COEFFICIENT) {
            return off;
        }
        let mut kq = q;
        if let Some(r) = light.range {
            let r = f64::from(r);
            kq = kq.max((1.0 / RANGE_FADE - 1.0) / (r * r));
        }
        EngineLight {
            color: capped(color),
            attenuation: [1.0, 0.0, kq.min(MAX_COEFFICIENT) as f32],
            ..off
        }
    };
    match light.kind {
        LightKind::Directional => EngineLight {
            color: capped(color.map(|c| c * intensity / REFERENCE_LUX)),
            ..off
        },
        LightKind::Point => falloff(off),
        LightKind::Spot { inner, outer } => {
            let (inner, outer) = (f64::from(inner), f64::from(outer));
            let middle = 0.5 * (inner + outer);
            let c = middle.cos();
            let exponent = if c < 1.0 {
                (0.5f64.ln() / c.ln()).min(MAX_EXPONENT)
            } else {
                MAX_EXPONENT
            };
            falloff(EngineLight {
                cutoff_deg: outer.to_degrees().min(90.0) as f32,
                exponent: exponent as f32,
                ..off
            })
        }
    }
}

fn lights_of(root: &Root) -> &[Light] {
    root.extensions
        .as_ref()
        .and_then(|e| e.khr_lights_punctual.as_ref())
        .map_or(&[], |l| l.lights.as_slice())
}

/// The light node `n` carries, if any (an index gltf-json has checked).
pub(crate) fn light_of_node(root: &Root, n: usize) -> Option<usize> {
    root.nodes
        .get(n)?
        .extensions
        .as_ref()?
        .khr_lights_punctual
        .as_ref()
        .map(|l| l.light.value())
}

/// Every light of the extension, checked (module doc).
pub(crate) fn read(ctx: &Ctx, root: &Root) -> Result<Vec<LightSpec>, ImportError> {
    let mut out = Vec::new();
    for (i, light) in lights_of(root).iter().enumerate() {
        let path = format!("extensions.KHR_lights_punctual.lights[{i}]");
        if !light.color.iter().all(|c| c.is_finite() && *c >= 0.0) {
            return Err(ctx.invalid(
                format!("{path}.color"),
                format!("must be finite and >= 0, got {:?}", light.color),
            ));
        }
        if !(light.intensity.is_finite() && light.intensity >= 0.0) {
            return Err(ctx.invalid(
                format!("{path}.intensity"),
                format!("must be finite and >= 0, got {}", light.intensity),
            ));
        }
        if let Some(r) = light.range
            && !(r.is_finite() && r > 0.0)
        {
            return Err(ctx.invalid(
                format!("{path}.range"),
                format!("must be finite and > 0, got {r}"),
            ));
        }
        let kind = match light.type_ {
            Checked::Valid(Type::Directional) => LightKind::Directional,
            Checked::Valid(Type::Point) => LightKind::Point,
            Checked::Valid(Type::Spot) => {
                let spot = light.spot.as_ref().ok_or_else(|| {
                    ctx.invalid(format!("{path}.spot"), "is required for a spot light")
                })?;
                let (inner, outer) = (spot.inner_cone_angle, spot.outer_cone_angle);
                let half_pi = std::f32::consts::FRAC_PI_2;
                if !(inner.is_finite() && (0.0..=half_pi).contains(&inner)) {
                    return Err(ctx.invalid(
                        format!("{path}.spot.innerConeAngle"),
                        format!("must be finite and within [0, pi/2] radians, got {inner}"),
                    ));
                }
                if !(outer.is_finite() && outer > 0.0 && outer <= half_pi) {
                    return Err(ctx.invalid(
                        format!("{path}.spot.outerConeAngle"),
                        format!("must be finite and within (0, pi/2] radians, got {outer}"),
                    ));
                }
                if outer < inner {
                    return Err(ctx.invalid(
                        format!("{path}.spot.outerConeAngle"),
                        format!("{outer} is less than innerConeAngle {inner}"),
                    ));
                }
                LightKind::Spot { inner, outer }
            }
            Checked::Invalid => {
                return Err(ctx.invalid(
                    format!("{path}.type"),
                    "is not one of directional, point, spot",
                ));
            }
        };
        out.push(LightSpec {
            index: i,
            name: light.name.clone().unwrap_or_default(),
            kind,
            color: light.color,
            intensity: light.intensity,
            range: light.range,
        });
    }
    Ok(out)
}

/// One light where the scene tabula creates it: glTF light `light` of node `node`, in the scene
/// tabula's (Z-up) frame.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Placed {
    pub light: usize,
    pub node: usize,
    pub position: DVec3,
    /// Unit.
    pub direction: DVec3,
}

/// The scene's lights.
#[derive(Debug, Default)]
pub(crate) struct SceneLights {
    /// In creation order: the sun first, then the others depth-first (at most [`MAX_LIGHTS`]).
    pub placed: Vec<Placed>,
    /// Whether `placed[0]` is the sun.
    pub sun: bool,
    pub notes: Vec<String>,
}

/// Places every light the scene reaches: one per path from the scene's roots to a light node.
pub(crate) fn place(root: &Root, tree: &Tree, specs: &[LightSpec]) -> SceneLights {
    let turn = DMat4::from_quat(y_up_to_z_up());
    let mut stack: Vec<(usize, DMat4)> = tree.roots.iter().rev().map(|&r| (r, turn)).collect();
    let mut all = Vec::new();
    let mut notes = Vec::new();
    while let Some((n, parent)) = stack.pop() {
        let Some((trs, kids)) = tree.nodes.get(&n) else {
            continue;
        };
        let world = parent * trs.matrix();
        if let Some(l) = light_of_node(root, n).filter(|&l| l < specs.len()) {
            let position = world.transform_point3(DVec3::ZERO);
            let direction = world.transform_vector3(DVec3::NEG_Z);
            let length = direction.length();
            if position.is_finite() && length.is_finite() && length > 1e-12 {
                all.push(Placed {
                    light: l,
                    node: n,
                    position,
                    direction: direction / length,
                });
            } else {
                notes.push(format!(
                    "nodes[{n}].extensions.KHR_lights_punctual: its light is not placed (the node's frame is degenerate)"
                ));
            }
        }
        stack.extend(kids.iter().rev().map(|&c| (c, world)));
    }
    let is_sun = |p: &Placed| {
        specs
            .get(p.light)
            .is_some_and(|s| s.kind == LightKind::Directional)
    };
    let sun = all.iter().position(is_sun);
    if let Some(s) = sun {
        let p = all.remove(s);
        all.insert(0, p);
    }
    if all.len() > MAX_LIGHTS {
        notes.push(format!(
            "KHR_lights_punctual: {} light instance(s) beyond the first {MAX_LIGHTS} not imported",
            all.len() - MAX_LIGHTS
        ));
        all.truncate(MAX_LIGHTS);
    }
    if all.len() > RENDERED_LIGHTS {
        notes.push(format!(
            "KHR_lights_punctual: {} lights; Specus draws the first {RENDERED_LIGHTS} of a frame",
            all.len()
        ));
    }
    SceneLights {
        placed: all,
        sun: sun.is_some(),
        notes,
    }
}

/// A unit vector as f32 literals, rounding residue (below 1e-9) dropped.
fn vec3_f32(v: DVec3) -> String {
    [v.x, v.y, v.z]
        .map(|x| f32_lit(if x.abs() < 1e-9 { 0.0 } else { x as f32 }))
        .join(", ")
}

fn vec3_f64(v: DVec3) -> String {
    [v.x, v.y, v.z].map(f64_lit).join(", ")
}

/// How a light reads in comments: `glTF light 1 "Lamp" (point, 40 cd, range 10 m)`.
pub(crate) fn describe(spec: &LightSpec) -> String {
    let unit = match spec.kind {
        LightKind::Directional => "lx",
        _ => "cd",
    };
    let range = match (spec.kind, spec.range) {
        (LightKind::Directional, _) | (_, None) => String::new(),
        (_, Some(r)) => format!(", range {r} m"),
    };
    let cone = match spec.kind {
        LightKind::Spot { inner, outer } => format!(", cone {inner}..{outer} rad"),
        _ => String::new(),
    };
    format!(
        "glTF light {} {} ({}, {} {unit}{range}{cone})",
        spec.index,
        text_comment(&spec.name),
        spec.kind.word(),
        spec.intensity
    )
}

/// The scene tabula's code for its lights (all empty without lights).
#[derive(Debug, Default)]
pub(crate) struct LightCode {
    /// Lines for the file's head comment, each starting ` * `.
    pub comment: String,
    /// Declarations at the start of `_new_`.
    pub locals: String,
    /// Statements of `_new_`.
    pub body: String,
}

/// The scene tabula's code for its lights. `node_name` names a node in comments.
pub(crate) fn scene_code(
    lights: &SceneLights,
    specs: &[LightSpec],
    node_name: &dyn Fn(usize) -> String,
) -> LightCode {
    if lights.placed.is_empty() {
        return LightCode::default();
    }
    let mut body = String::from(
        "    /* The model's lights (KHR_lights_punctual), in this cellula's frame: each hangs from this\n     * cellula, so that it lights the whole model. Intensities are mapped to colours with 1 lx as\n     * colour 1 (tabularium::import::lights). */\n",
    );
    for (k, p) in lights.placed.iter().enumerate() {
        let Some(spec) = specs.get(p.light) else {
            continue;
        };
        let e = engine_light(spec);
        let colour = e.color.map(f32_lit).join(", ");
        let att = e.attenuation.map(f32_lit).join(", ");
        let sun = k == 0 && lights.sun;
        let var = if sun { "sun" } else { "light" };
        body += &format!(
            "    /* {} of nodes[{}] {}{} */\n    {var} = ALI_SgCreateNode(UM_SG_LIGHT);\n",
            describe(spec),
            p.node,
            text_comment(&node_name(p.node)),
            if sun { ": the sun" } else { "" }
        );
        body += &match spec.kind {
            LightKind::Directional => format!(
                "    ALI_SgLightDirectional({var}, {}, {colour});\n",
                vec3_f32(p.direction)
            ),
            LightKind::Point => format!(
                "    ALI_SgLightPoint({var}, {}, {colour}, {att});\n",
                vec3_f64(p.position)
            ),
            LightKind::Spot { .. } => format!(
                "    ALI_SgLightSpot({var}, {}, {}, {colour}, {}, {}, {att});\n",
                vec3_f64(p.position),
                vec3_f32(p.direction),
                f32_lit(e.cutoff_deg),
                f32_lit(e.exponent)
            ),
        };
        body += &format!("    ALI_SgInitialize({var});\n    ALI_SgAttach({var}, UM_SG_CELLULA);\n");
        if sun {
            body += &format!(
                "    /* The sun shadows the whole model: a shadower on this cellula. */\n    shadower = ALI_SgCreateNode(UM_SG_SHADOWER);\n    ALI_SgShadower(shadower, sun, {SHADOW_MAP_SIZE}, UM_SG_SHADOW_PCF, {SHADOW_PCF_RADIUS});\n    ALI_SgShadowerBias(shadower, 0.0, 1.0, 0.0);\n    ALI_SgInitialize(shadower);\n    ALI_SgAttach(shadower, UM_SG_CELLULA);\n"
            );
        }
    }
    let (locals, comment) = if lights.sun {
        (
            "    u32 sun, light, shadower;\n",
            " * It creates the model's lights (KHR_lights_punctual) in its cellula, so that they light the\n * whole model; the first directional light, the sun, casts the model's shadows.\n",
        )
    } else {
        (
            "    u32 light;\n",
            " * It creates the model's lights (KHR_lights_punctual) in its cellula, so that they light the\n * whole model.\n",
        )
    };
    LightCode {
        comment: comment.to_string(),
        locals: locals.to_string(),
        body,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(kind: LightKind, color: [f32; 3], intensity: f32, range: Option<f32>) -> LightSpec {
        LightSpec {
            index: 0,
            name: String::new(),
            kind,
            color,
            intensity,
            range,
        }
    }

    #[test]
    fn directional_intensity_scales_the_colour_and_is_capped_keeping_hue() {
        let e = engine_light(&spec(LightKind::Directional, [1.0, 0.5, 0.25], 0.8, None));
        assert_eq!(e.color, [0.8, 0.4, 0.2]);
        assert_eq!(e.attenuation, [1.0, 0.0, 0.0]);
        let e = engine_light(&spec(
            LightKind::Directional,
            [1.0, 0.5, 0.25],
            100_000.0,
            None,
        ));
        assert_eq!(e.color, [1.0, 0.5, 0.25]);
        let e = engine_light(&spec(LightKind::Directional, [1.0; 3], 0.0, None));
        assert_eq!(e.color, [0.0; 3]);
    }

    #[test]
    fn point_lights_fall_off_as_the_inverse_square_of_candela_over_the_reference() {
        let e = engine_light(&spec(LightKind::Point, [1.0, 1.0, 0.5], 25.0, None));
        assert_eq!(e.color, [1.0, 1.0, 0.5]);
        let [kc, kl, kq] = e.attenuation.map(f64::from);
        assert_eq!((kc, kl), (1.0, 0.0));
        // Far away, colour * (I / E_ref) / d^2.
        let d = 50.0f64;
        let lux = 1.0 / (kc + kl * d + kq * d * d);
        assert!((lux / (25.0 / (d * d)) - 1.0).abs() < 0.02, "{lux}");
        // A short range fades the light to RANGE_FADE there.
        let e = engine_light(&spec(LightKind::Point, [1.0; 3], 25.0, Some(2.0)));
        let kq = f64::from(e.attenuation[2]);
        assert!((1.0 / (1.0 + kq * 4.0) - RANGE_FADE).abs() < 1e-6, "{kq}");
        // A long one changes nothing.
        let far = engine_light(&spec(LightKind::Point, [1.0; 3], 25.0, Some(1000.0)));
        assert_eq!(far.attenuation, [1.0, 0.0, 0.04]);
        // Dark lights stay finite.
        let off = engine_light(&spec(LightKind::Point, [1.0; 3], 0.0, None));
        assert_eq!(off.color, [0.0; 3]);
        let dim = engine_light(&spec(LightKind::Point, [1.0; 3], 1e-35, Some(1e-30)));
        assert!(dim.attenuation.iter().all(|k| k.is_finite()));
    }

    #[test]
    fn spot_cones_become_a_cutoff_and_an_exponent_halving_mid_penumbra() {
        let e = engine_light(&spec(
            LightKind::Spot {
                inner: 0.0,
                outer: std::f32::consts::FRAC_PI_4,
            },
            [1.0; 3],
            10.0,
            None,
        ));
        assert!((e.cutoff_deg - 45.0).abs() < 1e-4, "{}", e.cutoff_deg);
        let half = (std::f64::consts::PI / 8.0)
            .cos()
            .powf(f64::from(e.exponent));
        assert!((half - 0.5).abs() < 1e-4, "{half}");
        assert!((e.exponent - 8.75).abs() < 0.01, "{}", e.exponent);
        let wide = engine_light(&spec(
            LightKind::Spot {
                inner: 1.5,
                outer: std::f32::consts::FRAC_PI_2,
            },
            [1.0; 3],
            10.0,
            None,
        ));
        assert!(wide.cutoff_deg <= 90.0 && wide.cutoff_deg > 89.99);
        let thin = engine_light(&spec(
            LightKind::Spot {
                inner: 0.0,
                outer: 1e-30,
            },
            [1.0; 3],
            10.0,
            None,
        ));
        assert!(thin.exponent.is_finite() && thin.cutoff_deg > 0.0);
    }
}
