//! The constants of `ali.h`, with the ALI table ([`crate::ali_table`]) the source from which the
//! header is generated and the reference page in `psaltria/README.md` is checked.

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
        "UM_SG_VERTEX_COLORS_UNLIT",
        "0",
        "vertex colours replace lighting (seed G8)",
    ),
    (
        "UM_SG_VERTEX_COLORS_LIT",
        "1",
        "vertex colours multiply the lit colour (glTF COLOR_0)",
    ),
    ("UM_SG_TEXTURE_COLOR", "0", "texture role: a colour layer"),
    (
        "UM_SG_TEXTURE_NORMAL",
        "1",
        "texture role: a tangent-space normal map",
    ),
    (
        "UM_SG_TEXTURE_EMISSIVE",
        "2",
        "texture role: the emissive colour's map",
    ),
    (
        "UM_SG_TEXTURE_OCCLUSION",
        "3",
        "texture role: ambient occlusion (red channel)",
    ),
    ("UM_SG_WRAP_REPEAT", "0", "texture wrap: repeat"),
    (
        "UM_SG_WRAP_CLAMP",
        "1",
        "texture wrap: clamp to the edge texel",
    ),
    ("UM_SG_WRAP_MIRROR", "2", "texture wrap: mirrored repeat"),
    ("UM_SG_FILTER_NEAREST", "0", "texture filter: nearest texel"),
    (
        "UM_SG_FILTER_LINEAR",
        "1",
        "texture filter: bilinear (trilinear with mipmaps)",
    ),
    (
        "UM_SG_PROJECTOR",
        "8",
        "node kind: texture projector, attached to a group (projects onto its subtree)",
    ),
    (
        "UM_SG_SHADOWER",
        "9",
        "node kind: shadower, attached to a group (shadows its subtree)",
    ),
    (
        "UM_SG_LIGHTER",
        "10",
        "node kind: lighter, attached to a group (lights its subtree by spherical harmonics)",
    ),
    (
        "UM_SG_SH_JITTERED",
        "0",
        "SH sampling: jittered strata (the seed's)",
    ),
    (
        "UM_SG_SH_HAMMERSLEY",
        "1",
        "SH sampling: a randomly shifted Hammersley set",
    ),
    (
        "UM_SG_SH_UNSHADOWED",
        "0",
        "SH transfer: the clamped cosine alone",
    ),
    (
        "UM_SG_SH_SHADOWED",
        "1",
        "SH transfer: times the subtree's own visibility, traced",
    ),
    (
        "UM_SG_SHADOW_SIMPLE",
        "0",
        "shadow filter: the seed's hard compare",
    ),
    (
        "UM_SG_SHADOW_PCF",
        "1",
        "shadow filter: percentage-closer filtering",
    ),
    (
        "UM_SG_SHADOW_GRADIENT",
        "2",
        "shadow filter: gradient shadow mask, blurred",
    ),
    (
        "UM_SG_SHADOW_UNIFORM",
        "0",
        "shadow warp: orthographic, texel-snapped",
    ),
    (
        "UM_SG_SHADOW_LISPSM",
        "1",
        "shadow warp: light-space perspective shadow map",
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
