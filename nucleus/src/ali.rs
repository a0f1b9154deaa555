//! ALI: the host interface tabulae call (seed P1: `ALI_SetTabulaParamFloat`, `ALI_InstanceTranslatedCellula`).
//!
//! [`ALI_FUNCTIONS`] is the single source of truth: the `ali.h` header given to Carmina code is generated
//! from it ([`ali_header`]), and each program's imports are bound against it by name and signature.
//! Every call is checked (node ownership, kinds, ranges); a bad call stops only the calling tabula, with
//! a message naming the function.

use std::collections::BTreeMap;
use std::sync::Arc;

use ermes::{CameraDesc, LightDesc, NodeId, SgNodeDesc, SgNodeKind, TextureDesc};
use psaltria::{ValType, Value};
use tabularium::{Serial, Tabularium};

use crate::frame::{CellulaTransform, Frame};
use crate::scene_out::{self, Owner, SceneOut};

/// A tabula parameter value (seed T2, Interface portion).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ParamValue {
    Float(f64),
    Int(i64),
}

pub type Params = BTreeMap<u32, ParamValue>;

/// The ALI functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AliFn {
    SetTabulaParamFloat,
    SetTabulaParamInt,
    GetTabulaParamFloat,
    GetTabulaParamInt,
    InstanceTranslatedCellula,
    InstanceCellula,
    CellulaContent,
    CellulaLevel,
    SgVertexColor,
    CellulaOrbit,
    CanvasCreate,
    CanvasDelete,
    CanvasFill,
    CanvasRect,
    CanvasMoveTo,
    CanvasLineTo,
    CanvasCubicTo,
    CanvasClose,
    CanvasFillPath,
    CanvasStrokePath,
    CanvasGradientStop,
    CanvasRadialGradient,
    SgTextureFromCanvas,
    SgCreateNode,
    SgSetTranslation,
    SgMaterialColor,
    SgMaterialShininess,
    SgMaterialApplyMode,
    SgTextureFromTabula,
    SgAddVertex,
    SgAddTriangle,
    SgLightAmbient,
    SgLightDirectional,
    SgLightPoint,
    SgLightSpot,
    SgFog,
    SgMaterialCombine,
    SgCamera,
    SgInitialize,
    SgAttach,
    SgSetVisible,
    SgPrimitivesFromData,
    SgMaterialAlpha,
    SgCameraClip,
}

/// One entry of the ALI table.
#[derive(Debug)]
pub struct AliSignature {
    pub function: AliFn,
    pub name: &'static str,
    pub params: &'static [(ValType, &'static str)],
    pub ret: ValType,
    pub doc: &'static str,
}

use ValType::{F32, F64, I64, U32, Void};

pub const ALI_FUNCTIONS: &[AliSignature] = &[
    AliSignature {
        function: AliFn::SetTabulaParamFloat,
        name: "ALI_SetTabulaParamFloat",
        params: &[(U32, "key"), (F64, "value")],
        ret: Void,
        doc: "Sets a parameter for the next instanced cellula.",
    },
    AliSignature {
        function: AliFn::SetTabulaParamInt,
        name: "ALI_SetTabulaParamInt",
        params: &[(U32, "key"), (I64, "value")],
        ret: Void,
        doc: "Sets an integer parameter for the next instanced cellula.",
    },
    AliSignature {
        function: AliFn::GetTabulaParamFloat,
        name: "ALI_GetTabulaParamFloat",
        params: &[(U32, "key")],
        ret: F64,
        doc: "This tabula's parameter (0 when unset).",
    },
    AliSignature {
        function: AliFn::GetTabulaParamInt,
        name: "ALI_GetTabulaParamInt",
        params: &[(U32, "key")],
        ret: I64,
        doc: "This tabula's integer parameter (0 when unset).",
    },
    AliSignature {
        function: AliFn::InstanceTranslatedCellula,
        name: "ALI_InstanceTranslatedCellula",
        params: &[
            (U32, "serial"),
            (U32, "fixed"),
            (F64, "x"),
            (F64, "y"),
            (F64, "z"),
        ],
        ret: U32,
        doc: "Instances tabula `serial` in a child cellula translated by (x, y, z) metres, with the parameters set so far; returns the instance id. Its `_new_` runs after the caller returns.",
    },
    AliSignature {
        function: AliFn::InstanceCellula,
        name: "ALI_InstanceCellula",
        params: &[
            (U32, "serial"),
            (U32, "fixed"),
            (F64, "x"),
            (F64, "y"),
            (F64, "z"),
            (F64, "qx"),
            (F64, "qy"),
            (F64, "qz"),
            (F64, "qw"),
            (F64, "sx"),
            (F64, "sy"),
            (F64, "sz"),
        ],
        ret: U32,
        doc: "Instances tabula `serial` in a child cellula with a full transform: scale (sx, sy, sz), then rotation by the quaternion (qx, qy, qz, qw) (normalised), then translation by (x, y, z) metres, composed in f64 with the caller's frame; otherwise as ALI_InstanceTranslatedCellula.",
    },
    AliSignature {
        function: AliFn::CellulaContent,
        name: "ALI_CellulaContent",
        params: &[(F64, "radius"), (F64, "importance"), (F64, "min_score")],
        ret: Void,
        doc: "Says, for two-pass generation, what the caller's cellula holds: the radius (m) of its own content, the author's importance coefficient (0 never generates it) and the smallest weighted angular size (importance x radius / distance) at which it is generated at all. Detail levels follow with ALI_CellulaLevel; `_detail_(s32 level)` is then called whenever the level the cellula can afford changes (-1: nothing).",
    },
    AliSignature {
        function: AliFn::CellulaLevel,
        name: "ALI_CellulaLevel",
        params: &[
            (F64, "min_score"),
            (I64, "triangles"),
            (I64, "texture_bytes"),
            (I64, "instructions"),
        ],
        ret: U32,
        doc: "Adds the next detail level of the caller's cellula (cheapest first): the smallest weighted angular size at which it is worth generating and what it costs per frame (triangles, texture bytes, Carmina instructions per tick, all >= 0 and not below the previous level's). Returns the level's number.",
    },
    AliSignature {
        function: AliFn::CellulaOrbit,
        name: "ALI_CellulaOrbit",
        params: &[
            (F64, "semi_major"),
            (F64, "eccentricity"),
            (F64, "period"),
            (F64, "phase"),
            (F64, "qx"),
            (F64, "qy"),
            (F64, "qz"),
            (F64, "qw"),
        ],
        ret: Void,
        doc: "Puts the caller's cellula on a Kepler orbit about its parent cellula's centre, evaluated at simulation time: semi-major axis (m), eccentricity (0 <= e <= 0.999; 0 is a circle), period (s), mean anomaly at t = 0 (rad), and the quaternion turning the orbit's plane (x-y, perihelion on +x) into the parent's frame. The cellula's group moves every tick; its children move with it. The parent must be neither rotated nor scaled.",
    },
    AliSignature {
        function: AliFn::SgVertexColor,
        name: "ALI_SgVertexColor",
        params: &[
            (U32, "node"),
            (U32, "index"),
            (F64, "r"),
            (F64, "g"),
            (F64, "b"),
            (F64, "a"),
        ],
        ret: Void,
        doc: "Gives vertex `index` of a primitives node the colour (r, g, b, a) in 0..1. Once any vertex has a colour, every vertex has one (white until set) and the geometry is not lit: it shows exactly the colours set (seed G8).",
    },
    AliSignature {
        function: AliFn::CanvasCreate,
        name: "ALI_CanvasCreate",
        params: &[(U32, "width"), (U32, "height")],
        ret: U32,
        doc: "Creates a transparent 2D canvas of width x height pixels (1..4096 each) for drawing a procedural texture; returns its handle. Colours are straight-alpha RGBA in 0..1, coordinates pixels from the top-left corner; shapes are anti-aliased and composited source-over.",
    },
    AliSignature {
        function: AliFn::CanvasDelete,
        name: "ALI_CanvasDelete",
        params: &[(U32, "canvas")],
        ret: Void,
        doc: "Frees a canvas (textures made from it keep their pixels).",
    },
    AliSignature {
        function: AliFn::CanvasFill,
        name: "ALI_CanvasFill",
        params: &[
            (U32, "canvas"),
            (F64, "r"),
            (F64, "g"),
            (F64, "b"),
            (F64, "a"),
        ],
        ret: Void,
        doc: "Replaces every pixel of the canvas with the colour.",
    },
    AliSignature {
        function: AliFn::CanvasRect,
        name: "ALI_CanvasRect",
        params: &[
            (U32, "canvas"),
            (F64, "x"),
            (F64, "y"),
            (F64, "w"),
            (F64, "h"),
            (F64, "r"),
            (F64, "g"),
            (F64, "b"),
            (F64, "a"),
        ],
        ret: Void,
        doc: "Fills the rectangle (x, y, w, h) with the colour.",
    },
    AliSignature {
        function: AliFn::CanvasMoveTo,
        name: "ALI_CanvasMoveTo",
        params: &[(U32, "canvas"), (F64, "x"), (F64, "y")],
        ret: Void,
        doc: "Starts a new contour of the canvas' path at (x, y).",
    },
    AliSignature {
        function: AliFn::CanvasLineTo,
        name: "ALI_CanvasLineTo",
        params: &[(U32, "canvas"), (F64, "x"), (F64, "y")],
        ret: Void,
        doc: "Adds a line to (x, y) to the path.",
    },
    AliSignature {
        function: AliFn::CanvasCubicTo,
        name: "ALI_CanvasCubicTo",
        params: &[
            (U32, "canvas"),
            (F64, "x1"),
            (F64, "y1"),
            (F64, "x2"),
            (F64, "y2"),
            (F64, "x"),
            (F64, "y"),
        ],
        ret: Void,
        doc: "Adds a cubic Bezier curve with control points (x1, y1), (x2, y2) ending at (x, y) to the path.",
    },
    AliSignature {
        function: AliFn::CanvasClose,
        name: "ALI_CanvasClose",
        params: &[(U32, "canvas")],
        ret: Void,
        doc: "Closes the current contour of the path.",
    },
    AliSignature {
        function: AliFn::CanvasFillPath,
        name: "ALI_CanvasFillPath",
        params: &[
            (U32, "canvas"),
            (F64, "r"),
            (F64, "g"),
            (F64, "b"),
            (F64, "a"),
        ],
        ret: Void,
        doc: "Fills the path (non-zero winding) with the colour, then starts a new path.",
    },
    AliSignature {
        function: AliFn::CanvasStrokePath,
        name: "ALI_CanvasStrokePath",
        params: &[
            (U32, "canvas"),
            (F64, "width"),
            (F64, "r"),
            (F64, "g"),
            (F64, "b"),
            (F64, "a"),
        ],
        ret: Void,
        doc: "Strokes the path width pixels wide with the colour, then starts a new path.",
    },
    AliSignature {
        function: AliFn::CanvasGradientStop,
        name: "ALI_CanvasGradientStop",
        params: &[
            (U32, "canvas"),
            (F64, "t"),
            (F64, "r"),
            (F64, "g"),
            (F64, "b"),
            (F64, "a"),
        ],
        ret: Void,
        doc: "Adds a stop at position t (0..1, increasing) to the canvas' next gradient (at most 16).",
    },
    AliSignature {
        function: AliFn::CanvasRadialGradient,
        name: "ALI_CanvasRadialGradient",
        params: &[
            (U32, "canvas"),
            (F64, "cx"),
            (F64, "cy"),
            (F64, "radius"),
            (F64, "x"),
            (F64, "y"),
            (F64, "w"),
            (F64, "h"),
        ],
        ret: Void,
        doc: "Fills the rectangle (x, y, w, h) with a radial gradient of the stops added so far, from the centre (cx, cy) out to radius, padded beyond; the stops are then cleared.",
    },
    AliSignature {
        function: AliFn::SgTextureFromCanvas,
        name: "ALI_SgTextureFromCanvas",
        params: &[(U32, "node"), (U32, "canvas")],
        ret: Void,
        doc: "Sets a texture node's image to the canvas' current pixels.",
    },
    AliSignature {
        function: AliFn::SgCreateNode,
        name: "ALI_SgCreateNode",
        params: &[(U32, "kind")],
        ret: U32,
        doc: "Creates a scene-graph node of kind UM_SG_*; returns its handle.",
    },
    AliSignature {
        function: AliFn::SgSetTranslation,
        name: "ALI_SgSetTranslation",
        params: &[(U32, "node"), (F64, "x"), (F64, "y"), (F64, "z")],
        ret: Void,
        doc: "Sets a group or mesh node's translation relative to its parent.",
    },
    AliSignature {
        function: AliFn::SgMaterialColor,
        name: "ALI_SgMaterialColor",
        params: &[
            (U32, "node"),
            (U32, "which"),
            (F32, "r"),
            (F32, "g"),
            (F32, "b"),
            (F32, "a"),
        ],
        ret: Void,
        doc: "Sets a material colour: UM_SG_AMBIENT, _DIFFUSE (a = opacity), _SPECULAR or _EMISSIVE.",
    },
    AliSignature {
        function: AliFn::SgMaterialShininess,
        name: "ALI_SgMaterialShininess",
        params: &[(U32, "node"), (F32, "shininess")],
        ret: Void,
        doc: "Sets a material's specular exponent.",
    },
    AliSignature {
        function: AliFn::SgMaterialApplyMode,
        name: "ALI_SgMaterialApplyMode",
        params: &[(U32, "node"), (U32, "mode")],
        ret: Void,
        doc: "Sets how the material's texture combines with light: UM_TEXT_F_AM_*.",
    },
    AliSignature {
        function: AliFn::SgTextureFromTabula,
        name: "ALI_SgTextureFromTabula",
        params: &[(U32, "node"), (U32, "serial")],
        ret: Void,
        doc: "Fills a texture node with the PNG image in tabula `serial`'s Data portion.",
    },
    AliSignature {
        function: AliFn::SgAddVertex,
        name: "ALI_SgAddVertex",
        params: &[
            (U32, "node"),
            (F32, "x"),
            (F32, "y"),
            (F32, "z"),
            (F32, "nx"),
            (F32, "ny"),
            (F32, "nz"),
            (F32, "u"),
            (F32, "v"),
        ],
        ret: U32,
        doc: "Appends a vertex to a primitives node; returns its index.",
    },
    AliSignature {
        function: AliFn::SgAddTriangle,
        name: "ALI_SgAddTriangle",
        params: &[(U32, "node"), (U32, "a"), (U32, "b"), (U32, "c")],
        ret: Void,
        doc: "Appends a counter-clockwise triangle of vertex indices.",
    },
    AliSignature {
        function: AliFn::SgLightAmbient,
        name: "ALI_SgLightAmbient",
        params: &[(U32, "node"), (F32, "r"), (F32, "g"), (F32, "b")],
        ret: Void,
        doc: "Makes a light node an ambient light.",
    },
    AliSignature {
        function: AliFn::SgLightDirectional,
        name: "ALI_SgLightDirectional",
        params: &[
            (U32, "node"),
            (F32, "dx"),
            (F32, "dy"),
            (F32, "dz"),
            (F32, "r"),
            (F32, "g"),
            (F32, "b"),
        ],
        ret: Void,
        doc: "Makes a light node a directional light shining along (dx, dy, dz).",
    },
    AliSignature {
        function: AliFn::SgLightPoint,
        name: "ALI_SgLightPoint",
        params: &[
            (U32, "node"),
            (F64, "x"),
            (F64, "y"),
            (F64, "z"),
            (F32, "r"),
            (F32, "g"),
            (F32, "b"),
            (F32, "kc"),
            (F32, "kl"),
            (F32, "kq"),
        ],
        ret: Void,
        doc: "Makes a light node a point light at (x, y, z) in its parent's frame, attenuated by 1 / (kc + kl d + kq d^2) at distance d (kc, kl, kq >= 0, not all 0; 1, 0, 0 is none).",
    },
    AliSignature {
        function: AliFn::SgLightSpot,
        name: "ALI_SgLightSpot",
        params: &[
            (U32, "node"),
            (F64, "x"),
            (F64, "y"),
            (F64, "z"),
            (F32, "dx"),
            (F32, "dy"),
            (F32, "dz"),
            (F32, "r"),
            (F32, "g"),
            (F32, "b"),
            (F32, "cutoff_deg"),
            (F32, "exponent"),
            (F32, "kc"),
            (F32, "kl"),
            (F32, "kq"),
        ],
        ret: Void,
        doc: "Makes a light node a spot light at (x, y, z) shining along (dx, dy, dz): inside the cone of half-angle `cutoff_deg` (0..90] the light is scaled by cos(angle)^exponent and attenuated as a point light; outside it, nothing.",
    },
    AliSignature {
        function: AliFn::SgFog,
        name: "ALI_SgFog",
        params: &[
            (U32, "node"),
            (U32, "mode"),
            (F32, "start"),
            (F32, "end"),
            (F32, "density"),
            (F32, "r"),
            (F32, "g"),
            (F32, "b"),
        ],
        ret: Void,
        doc: "Makes a fog node: UM_SG_FOG_LINEAR (from `start` to `end` metres from the eye), _EXP or _EXP2 (with `density` per metre), of colour (r, g, b); attached to a group, it fogs that group's subtree (the nearest fog wins).",
    },
    AliSignature {
        function: AliFn::SgMaterialCombine,
        name: "ALI_SgMaterialCombine",
        params: &[(U32, "node"), (U32, "combine")],
        ret: Void,
        doc: "Sets how a material's second texture combines with its first: UM_TEXT_F_AM_MODULATE, _ADD, _BLEND (soft add) or _DECAL; further textures (up to 8 per material) modulate.",
    },
    AliSignature {
        function: AliFn::SgCamera,
        name: "ALI_SgCamera",
        params: &[
            (U32, "node"),
            (F64, "ex"),
            (F64, "ey"),
            (F64, "ez"),
            (F64, "tx"),
            (F64, "ty"),
            (F64, "tz"),
            (F32, "fov_y_deg"),
        ],
        ret: Void,
        doc: "Places a camera node at eye (ex, ey, ez) looking at (tx, ty, tz), Z up, in the tabula's cellula frame.",
    },
    AliSignature {
        function: AliFn::SgInitialize,
        name: "ALI_SgInitialize",
        params: &[(U32, "node")],
        ret: Void,
        doc: "Sends the node's description (SetSgNode) and builds it (InitializeSgNode); may be repeated after edits.",
    },
    AliSignature {
        function: AliFn::SgAttach,
        name: "ALI_SgAttach",
        params: &[(U32, "child"), (U32, "parent")],
        ret: Void,
        doc: "Attaches a node to one of the tabula's nodes, or to UM_SG_CELLULA (the tabula's cellula) or UM_SG_ROOT.",
    },
    AliSignature {
        function: AliFn::SgSetVisible,
        name: "ALI_SgSetVisible",
        params: &[(U32, "node"), (U32, "visible")],
        ret: Void,
        doc: "Shows (visible != 0) or hides one of the tabula's nodes and its subtree.",
    },
    AliSignature {
        function: AliFn::SgPrimitivesFromData,
        name: "ALI_SgPrimitivesFromData",
        params: &[(U32, "node"), (U32, "item"), (U32, "flags")],
        ret: U32,
        doc: "Fills a primitives node from Data item number `item` (from 0, in name order) of the calling tabula, a mesh in the Tabularium mesh format; flag UM_SG_DATA_COLORS also sends its vertex colours (which turn lighting off). Returns its triangle count.",
    },
    AliSignature {
        function: AliFn::SgMaterialAlpha,
        name: "ALI_SgMaterialAlpha",
        params: &[(U32, "node"), (U32, "mode"), (F32, "cutoff")],
        ret: Void,
        doc: "Sets how a material uses alpha: UM_SG_ALPHA_OPAQUE, _MASK (fragments with alpha below `cutoff`, 0..1, are not drawn) or _BLEND.",
    },
    AliSignature {
        function: AliFn::SgCameraClip,
        name: "ALI_SgCameraClip",
        params: &[(U32, "node"), (F32, "near"), (F32, "far")],
        ret: Void,
        doc: "Sets a camera node's near and far clip distances in metres (0 < near < far); call it after ALI_SgCamera, which resets them to 0.1 and 1000.",
    },
];

/// Constants defined in `ali.h`: (name, value, comment).
pub const ALI_CONSTANTS: &[(&str, &str, &str)] = &[
    ("UM_VB_MESS_X_DIMENSION", "1", "parameter: box width (m)"),
    ("UM_VB_MESS_Y_DIMENSION", "2", "parameter: box length (m)"),
    ("UM_VB_MESS_Z_DIMENSION", "3", "parameter: box height (m)"),
    (
        "UM_VB_MESS_TEXTURE",
        "4",
        "parameter: texture tabula serial",
    ),
    (
        "UM_VB_MESS_TEST_0",
        "5",
        "parameter: test selector (texture apply mode in the test Spatium)",
    ),
    (
        "UM_VB_MESS_COLOR_R",
        "6",
        "parameter: diffuse colour, red (0..1)",
    ),
    (
        "UM_VB_MESS_COLOR_G",
        "7",
        "parameter: diffuse colour, green (0..1)",
    ),
    (
        "UM_VB_MESS_COLOR_B",
        "8",
        "parameter: diffuse colour, blue (0..1)",
    ),
    ("UM_TEXT_F_AM_REPLACE", "0", "apply mode: C = Tex"),
    ("UM_TEXT_F_AM_MODULATE", "1", "apply mode: C = Tex * Ill"),
    (
        "UM_TEXT_F_AM_ADD",
        "2",
        "apply mode (hard add): C = saturate(Tex + Ill)",
    ),
    (
        "UM_TEXT_F_AM_BLEND",
        "3",
        "apply mode (soft add): C = (1 - Ill) * Tex + Ill",
    ),
    (
        "UM_TEXT_F_AM_DECAL",
        "4",
        "apply mode: C = (1 - Tex.a) * Ill + Tex.a * Tex",
    ),
    ("UM_SG_GROUP", "0", "node kind"),
    ("UM_SG_MESH", "1", "node kind"),
    ("UM_SG_MATERIAL", "2", "node kind"),
    ("UM_SG_PRIMITIVES", "3", "node kind"),
    ("UM_SG_TEXTURE", "4", "node kind"),
    ("UM_SG_LIGHT", "5", "node kind"),
    ("UM_SG_CAMERA", "6", "node kind"),
    (
        "UM_SG_FOG",
        "7",
        "node kind: fog, attached to a group (applies to its subtree)",
    ),
    (
        "UM_SG_FOG_LINEAR",
        "0",
        "fog mode: f = (end - z) / (end - start)",
    ),
    ("UM_SG_FOG_EXP", "1", "fog mode: f = exp(-density z)"),
    ("UM_SG_FOG_EXP2", "2", "fog mode: f = exp(-(density z)^2)"),
    ("UM_SG_ROOT", "0u", "node handle: the scene root"),
    (
        "UM_SG_CELLULA",
        "0xFFFFFFFFu",
        "node handle: the calling tabula's cellula",
    ),
    ("UM_SG_AMBIENT", "0", "material colour"),
    ("UM_SG_DIFFUSE", "1", "material colour"),
    ("UM_SG_SPECULAR", "2", "material colour"),
    ("UM_SG_EMISSIVE", "3", "material colour"),
    (
        "UM_SG_ALPHA_OPAQUE",
        "0",
        "material alpha mode: alpha ignored",
    ),
    (
        "UM_SG_ALPHA_MASK",
        "1",
        "material alpha mode: cut out below the cutoff",
    ),
    (
        "UM_SG_ALPHA_BLEND",
        "2",
        "material alpha mode: blended over what is behind, drawn after opaque objects, far to near",
    ),
    (
        "UM_SG_DATA_COLORS",
        "1",
        "ALI_SgPrimitivesFromData flag: send the vertex colours",
    ),
];

/// Handle Carmina code uses for "my cellula's group node".
pub const CELLULA_HANDLE: u32 = 0xFFFF_FFFF;

fn c_type(t: ValType) -> &'static str {
    match t {
        ValType::Void => "void",
        ValType::I32 => "s32",
        ValType::U32 => "u32",
        ValType::I64 => "s64",
        ValType::U64 => "u64",
        ValType::F32 => "f32",
        ValType::F64 => "f64",
    }
}

/// The text of `ali.h`, generated from [`ALI_FUNCTIONS`] and [`ALI_CONSTANTS`].
pub fn ali_header() -> String {
    let mut h = String::from(
        "/* ali.h: the Ultraport host interface (ALI), generated by the Nucleus. */\n#ifndef ALI_H\n#define ALI_H\n\n#define UM_UNIT_M(x) ((f64)(x))\n#define UM_UNIT_CM(x) ((f64)(x) / 100.0)\n\n",
    );
    for (name, value, comment) in ALI_CONSTANTS {
        h.push_str(&format!("#define {name} {value} /* {comment} */\n"));
    }
    h.push('\n');
    for f in ALI_FUNCTIONS {
        let params: Vec<String> = f
            .params
            .iter()
            .map(|(t, n)| format!("{} {n}", c_type(*t)))
            .collect();
        h.push_str(&format!(
            "/* {} */\n{} {}({});\n",
            f.doc,
            c_type(f.ret),
            f.name,
            params.join(", ")
        ));
    }
    h.push_str("\n#endif\n");
    h
}

/// Binds a program's imports to ALI functions; `Err(name, signature_mismatch)` for the first bad one.
pub fn bind_imports(imports: &[psaltria::Import]) -> Result<Vec<AliFn>, (String, bool)> {
    imports
        .iter()
        .map(|imp| {
            let sig = ALI_FUNCTIONS
                .iter()
                .find(|f| f.name == imp.name)
                .ok_or((imp.name.clone(), false))?;
            let same = sig.ret == imp.ret
                && sig.params.len() == imp.params.len()
                && sig.params.iter().zip(&imp.params).all(|((a, _), b)| a == b);
            if same {
                Ok(sig.function)
            } else {
                Err((imp.name.clone(), true))
            }
        })
        .collect()
}

/// A cellula instanced by a tabula, waiting for its constructor to run.
#[derive(Debug, Clone)]
pub struct Spawn {
    pub serial: Serial,
    pub parent: usize,
    pub params: Params,
    pub transform: CellulaTransform,
    pub fixed: bool,
    pub instance: u32,
}

/// Nucleus state that ALI calls change.
#[derive(Debug)]
pub struct HostState {
    pub scene: SceneOut,
    pub pending_params: Params,
    pub spawns: Vec<Spawn>,
    pub next_instance: u32,
    pub textures: BTreeMap<Serial, Arc<TextureDesc>>,
    /// What instances declared for generation (`ALI_CellulaContent`, `ALI_CellulaLevel`), by
    /// instance index.
    pub content: BTreeMap<usize, crate::generation::Content>,
    /// Set when `content` changed since the Nucleus last read it.
    pub content_changed: bool,
    /// Radii of the instances' own content (`ALI_CellulaContent`), by instance index.
    pub radius: BTreeMap<usize, f64>,
    /// The ultranaut: the instance that last set a camera, and the eye in its cellula's frame.
    pub ultranaut: Option<(usize, [f64; 3])>,
    /// Orbits declared since the Nucleus last read them (`ALI_CellulaOrbit`), by instance index.
    pub orbits: Vec<(usize, crate::cellula::Motion)>,
    /// Procedural-texture canvases (`ALI_Canvas*`).
    pub canvases: crate::canvas::Canvases,
}

impl HostState {
    pub fn new() -> Self {
        HostState {
            scene: SceneOut::new(),
            pending_params: Params::new(),
            spawns: Vec::new(),
            next_instance: 0,
            textures: BTreeMap::new(),
            content: BTreeMap::new(),
            content_changed: false,
            radius: BTreeMap::new(),
            ultranaut: None,
            orbits: Vec::new(),
            canvases: crate::canvas::Canvases::default(),
        }
    }
}

impl Default for HostState {
    fn default() -> Self {
        Self::new()
    }
}

/// One ALI call's view of the world: the caller and the state it may change.
#[derive(Debug)]
pub struct AliCall<'a> {
    pub caller: usize,
    /// The caller's tabula.
    pub serial: Serial,
    pub cellula_group: NodeId,
    /// The caller's cellula frame relative to the root cellula, in metres.
    pub cellula_frame: Frame,
    pub own_params: &'a Params,
    pub bindings: &'a [AliFn],
    pub state: &'a mut HostState,
    pub tabularium: &'a Tabularium,
    /// Running a texture tabula's `_texture_`: only the canvas functions are allowed.
    pub painter: bool,
}

pub(crate) fn f(args: &[Value], i: usize) -> f64 {
    args.get(i).map(Value::as_f64).unwrap_or(0.0)
}
pub(crate) fn u(args: &[Value], i: usize) -> u32 {
    args.get(i).map(|v| v.as_i64() as u32).unwrap_or(0)
}
pub(crate) fn finite(values: &[f64], what: &str) -> Result<(), String> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(format!("{what} must be finite, got {values:?}"))
    }
}

impl AliCall<'_> {
    pub(crate) fn owner(&self) -> Owner {
        Owner::Instance(self.caller)
    }

    pub(crate) fn node(&self, handle: u32) -> NodeId {
        if handle == CELLULA_HANDLE {
            self.cellula_group
        } else {
            NodeId(handle)
        }
    }

    pub(crate) fn desc(&mut self, handle: u32) -> Result<&mut SgNodeDesc, String> {
        let owner = self.owner();
        let id = self.node(handle);
        self.state.scene.desc_mut(owner, id)
    }

    fn texture(&mut self, serial: Serial) -> Result<Arc<TextureDesc>, String> {
        if let Some(t) = self.state.textures.get(&serial) {
            return Ok(t.clone());
        }
        let tabula = self
            .tabularium
            .get(serial)
            .ok_or_else(|| format!("no tabula with serial {serial}"))?;
        let item = tabula
            .data
            .values()
            .find(|d| d.name.to_ascii_lowercase().ends_with(".png"))
            .ok_or_else(|| {
                format!(
                    "tabula {} has no PNG image in its Data portion",
                    tabula.qualified_name()
                )
            })?;
        let img = image::load_from_memory_with_format(&item.bytes, image::ImageFormat::Png)
            .map_err(|e| format!("tabula {}: {}: {e}", tabula.qualified_name(), item.name))?
            .to_rgba8();
        let desc = Arc::new(TextureDesc {
            width: img.width(),
            height: img.height(),
            rgba8: img.into_raw(),
        });
        self.state.textures.insert(serial, desc.clone());
        Ok(desc)
    }

    /// Runs one ALI function.
    pub fn dispatch(&mut self, function: AliFn, a: &[Value]) -> Result<Value, String> {
        let canvas = matches!(
            function,
            AliFn::CanvasCreate
                | AliFn::CanvasDelete
                | AliFn::CanvasFill
                | AliFn::CanvasRect
                | AliFn::CanvasMoveTo
                | AliFn::CanvasLineTo
                | AliFn::CanvasCubicTo
                | AliFn::CanvasClose
                | AliFn::CanvasFillPath
                | AliFn::CanvasStrokePath
                | AliFn::CanvasGradientStop
                | AliFn::CanvasRadialGradient
        );
        if self.painter && !canvas {
            return Err("only the ALI_Canvas* functions may be called from _texture_".into());
        }
        if canvas {
            return self.canvas_call(function, a);
        }
        match function {
            AliFn::SetTabulaParamFloat => {
                self.state
                    .pending_params
                    .insert(u(a, 0), ParamValue::Float(f(a, 1)));
            }
            AliFn::SetTabulaParamInt => {
                self.state.pending_params.insert(
                    u(a, 0),
                    ParamValue::Int(a.get(1).map(Value::as_i64).unwrap_or(0)),
                );
            }
            AliFn::GetTabulaParamFloat => {
                let v = match self.own_params.get(&u(a, 0)) {
                    Some(ParamValue::Float(x)) => *x,
                    Some(ParamValue::Int(i)) => *i as f64,
                    None => 0.0,
                };
                return Ok(Value::F64(v));
            }
            AliFn::GetTabulaParamInt => {
                let v = match self.own_params.get(&u(a, 0)) {
                    Some(ParamValue::Int(i)) => *i,
                    Some(ParamValue::Float(x)) => *x as i64,
                    None => 0,
                };
                return Ok(Value::I64(v));
            }
            AliFn::InstanceTranslatedCellula => {
                let serial = Serial(u64::from(u(a, 0)));
                if self.tabularium.get(serial).is_none() {
                    return Err(format!("no tabula with serial {serial}"));
                }
                let translation = [f(a, 2), f(a, 3), f(a, 4)];
                finite(&translation, "the translation")?;
                let instance = self.state.next_instance;
                self.state.next_instance += 1;
                let params = std::mem::take(&mut self.state.pending_params);
                self.state.spawns.push(Spawn {
                    serial,
                    parent: self.caller,
                    params,
                    transform: CellulaTransform::translated(translation),
                    fixed: u(a, 1) != 0,
                    instance,
                });
                return Ok(Value::U32(instance));
            }
            AliFn::SgCreateNode => {
                let kind = match u(a, 0) {
                    0 => SgNodeKind::Group,
                    1 => SgNodeKind::Mesh,
                    2 => SgNodeKind::Material,
                    3 => SgNodeKind::Primitives,
                    4 => SgNodeKind::Texture,
                    5 => SgNodeKind::Light,
                    6 => SgNodeKind::Camera,
                    7 => SgNodeKind::Fog,
                    k => {
                        return Err(format!(
                            "node kind {k} is not one of UM_SG_GROUP..UM_SG_FOG"
                        ));
                    }
                };
                let owner = self.owner();
                return Ok(Value::U32(self.state.scene.create(owner, kind).0));
            }
            AliFn::SgSetTranslation => {
                let t = [f(a, 1), f(a, 2), f(a, 3)];
                finite(&t, "the translation")?;
                scene_out::transform(self.desc(u(a, 0))?)?.translation = t;
            }
            AliFn::SgMaterialColor => {
                let c = [
                    f(a, 2) as f32,
                    f(a, 3) as f32,
                    f(a, 4) as f32,
                    f(a, 5) as f32,
                ];
                finite(&c.map(f64::from), "a colour")?;
                let m = scene_out::material(self.desc(u(a, 0))?)?;
                match u(a, 1) {
                    0 => m.ambient = [c[0], c[1], c[2]],
                    1 => m.diffuse = c,
                    2 => m.specular = [c[0], c[1], c[2]],
                    3 => m.emissive = [c[0], c[1], c[2]],
                    w => {
                        return Err(format!(
                            "material colour {w} is not one of UM_SG_AMBIENT..UM_SG_EMISSIVE"
                        ));
                    }
                }
            }
            AliFn::SgMaterialShininess => {
                let s = f(a, 1);
                finite(&[s], "the shininess")?;
                scene_out::material(self.desc(u(a, 0))?)?.shininess = s as f32;
            }
            AliFn::SgMaterialApplyMode => {
                let mode = scene_out::apply_mode(u(a, 1))?;
                scene_out::material(self.desc(u(a, 0))?)?.apply_mode = mode;
            }
            AliFn::SgTextureFromTabula => {
                let tex = self.texture(Serial(u64::from(u(a, 1))))?;
                match self.desc(u(a, 0))? {
                    SgNodeDesc::Texture(t) => *t = (*tex).clone(),
                    other => {
                        return Err(format!(
                            "expected a texture node, found a {:?} node",
                            other.kind()
                        ));
                    }
                }
            }
            AliFn::SgAddVertex => {
                let v: Vec<f64> = (1..9).map(|i| f(a, i)).collect();
                finite(&v, "vertex attributes")?;
                let p = scene_out::primitives(self.desc(u(a, 0))?)?;
                let index = u32::try_from(p.positions.len())
                    .map_err(|_| "too many vertices".to_string())?;
                p.positions.push([v[0] as f32, v[1] as f32, v[2] as f32]);
                p.normals.push([v[3] as f32, v[4] as f32, v[5] as f32]);
                p.uvs.push([v[6] as f32, v[7] as f32]);
                if !p.colors.is_empty() {
                    p.colors.push([1.0; 4]);
                }
                return Ok(Value::U32(index));
            }
            AliFn::SgAddTriangle => {
                let tri = [u(a, 1), u(a, 2), u(a, 3)];
                let p = scene_out::primitives(self.desc(u(a, 0))?)?;
                let n = p.positions.len();
                if let Some(bad) = tri.iter().find(|&&i| i as usize >= n) {
                    return Err(format!(
                        "vertex index {bad} out of range (the node has {n} vertices)"
                    ));
                }
                p.indices.extend_from_slice(&tri);
            }
            AliFn::SgLightAmbient => {
                let color = [f(a, 1) as f32, f(a, 2) as f32, f(a, 3) as f32];
                finite(&color.map(f64::from), "a colour")?;
                match self.desc(u(a, 0))? {
                    SgNodeDesc::Light(l) => *l = LightDesc::Ambient { color },
                    other => {
                        return Err(format!(
                            "expected a light node, found a {:?} node",
                            other.kind()
                        ));
                    }
                }
            }
            AliFn::SgLightDirectional => {
                let v: Vec<f32> = (1..7).map(|i| f(a, i) as f32).collect();
                finite(
                    &v.iter().map(|&x| f64::from(x)).collect::<Vec<_>>(),
                    "the light",
                )?;
                if v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0 {
                    return Err("a directional light needs a non-zero direction".into());
                }
                match self.desc(u(a, 0))? {
                    SgNodeDesc::Light(l) => {
                        *l = LightDesc::Directional {
                            direction: [v[0], v[1], v[2]],
                            color: [v[3], v[4], v[5]],
                        }
                    }
                    other => {
                        return Err(format!(
                            "expected a light node, found a {:?} node",
                            other.kind()
                        ));
                    }
                }
            }
            AliFn::SgCamera => {
                let v: Vec<f64> = (1..8).map(|i| f(a, i)).collect();
                finite(&v, "the camera")?;
                let fov = v[6] as f32;
                if !(1.0..=179.0).contains(&fov) {
                    return Err(format!(
                        "camera field of view {fov} is not within 1..179 degrees"
                    ));
                }
                let frame = self.cellula_frame;
                self.state.ultranaut = Some((self.caller, [v[0], v[1], v[2]]));
                let eye = frame.point([v[0], v[1], v[2]]);
                let target = frame.point([v[3], v[4], v[5]]);
                if eye == target {
                    return Err("the camera eye and target coincide".into());
                }
                let d = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
                let up = frame.vector([0.0, 0.0, 1.0]);
                let along_up = match frame.linear {
                    None => d[0].hypot(d[1]) <= 1e-9 * d[2].abs(),
                    Some(_) => {
                        let c = [
                            d[1] * up[2] - d[2] * up[1],
                            d[2] * up[0] - d[0] * up[2],
                            d[0] * up[1] - d[1] * up[0],
                        ];
                        let len = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                        len(c) <= 1e-9 * len(d) * len(up)
                    }
                };
                if along_up {
                    return Err(
                        "the camera looks straight up or down, along its up axis (Z)".into(),
                    );
                }
                let up = match frame.linear {
                    None => CameraDesc::default().up,
                    Some(_) => up.map(|x| x as f32),
                };
                match self.desc(u(a, 0))? {
                    SgNodeDesc::Camera(c) => {
                        *c = CameraDesc {
                            eye,
                            target,
                            up,
                            fov_y_deg: fov,
                            ..CameraDesc::default()
                        }
                    }
                    other => {
                        return Err(format!(
                            "expected a camera node, found a {:?} node",
                            other.kind()
                        ));
                    }
                }
            }
            AliFn::SgInitialize => {
                let owner = self.owner();
                let id = self.node(u(a, 0));
                self.state.scene.initialize(owner, id)?;
            }
            AliFn::SgSetVisible => {
                let id = self.node(u(a, 0));
                // A tabula may hide its own cellula (owned by the Nucleus) as well as its nodes.
                let owner = if id == self.cellula_group {
                    Owner::Nucleus
                } else {
                    self.owner()
                };
                self.state.scene.set_visible(owner, id, u(a, 1) != 0)?;
            }
            AliFn::InstanceCellula => return self.instance_cellula(a),
            AliFn::CellulaContent => self.cellula_content(a)?,
            AliFn::CellulaLevel => return self.cellula_level(a),
            AliFn::SgVertexColor => self.vertex_color(a)?,
            AliFn::CellulaOrbit => self.cellula_orbit(a)?,
            AliFn::CanvasCreate
            | AliFn::CanvasDelete
            | AliFn::CanvasFill
            | AliFn::CanvasRect
            | AliFn::CanvasMoveTo
            | AliFn::CanvasLineTo
            | AliFn::CanvasCubicTo
            | AliFn::CanvasClose
            | AliFn::CanvasFillPath
            | AliFn::CanvasStrokePath
            | AliFn::CanvasGradientStop
            | AliFn::CanvasRadialGradient
            | AliFn::SgTextureFromCanvas => return self.canvas_call(function, a),
            AliFn::SgPrimitivesFromData => return self.primitives_from_data(a),
            AliFn::SgMaterialAlpha => self.material_alpha(a)?,
            AliFn::SgLightPoint => self.light_point(a)?,
            AliFn::SgLightSpot => self.light_spot(a)?,
            AliFn::SgFog => self.fog(a)?,
            AliFn::SgMaterialCombine => self.material_combine(a)?,
            AliFn::SgCameraClip => self.camera_clip(a)?,
            AliFn::SgAttach => {
                let owner = self.owner();
                let (child, parent) = (self.node(u(a, 0)), self.node(u(a, 1)));
                if parent == self.cellula_group {
                    self.state.scene.desc_mut(owner, child)?;
                    self.state.scene.attach_any(child, parent);
                } else {
                    self.state.scene.attach(owner, child, parent)?;
                }
            }
        }
        Ok(Value::Void)
    }
}

impl psaltria::Host for AliCall<'_> {
    fn call(&mut self, import: usize, args: &[Value]) -> Result<Value, psaltria::HostError> {
        let function = *self
            .bindings
            .get(import)
            .ok_or_else(|| psaltria::HostError(format!("import {import} is not bound")))?;
        let name = ALI_FUNCTIONS
            .iter()
            .find(|s| s.function == function)
            .map(|s| s.name)
            .unwrap_or("ALI");
        self.dispatch(function, args)
            .map_err(|e| psaltria::HostError(format!("{name}: {e}")))
    }
}
