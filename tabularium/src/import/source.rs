//! Reading a model: the `.glb` container or `.gltf` JSON, its validation, and the bytes of its buffers
//! and images — embedded in the GLB binary chunk, in `data:` URIs (base64), or in external files
//! resolved relative to the model's folder through [`Resources`].

use std::borrow::Cow;
use std::path::{Path, PathBuf};

use gltf::json::Root;
use gltf::json::validation::Validate;

use super::error::{Ctx, ImportError};

/// Where external URIs of a model are read from.
pub trait Resources {
    /// The bytes of the resource at `path` (a URI already percent-decoded, relative to the model),
    /// or the full path tried and why it failed.
    fn read(&self, path: &str) -> Result<Vec<u8>, (PathBuf, std::io::Error)>;
}

/// Resolves external URIs as files in a folder (the model's own). Only regular files are read.
#[derive(Debug, Clone)]
pub struct Folder(pub PathBuf);

impl Resources for Folder {
    fn read(&self, path: &str) -> Result<Vec<u8>, (PathBuf, std::io::Error)> {
        let full = self.0.join(path);
        let fail = |e| (full.clone(), e);
        let meta = std::fs::metadata(&full).map_err(fail)?;
        if !meta.is_file() {
            return Err(fail(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "not a regular file",
            )));
        }
        std::fs::read(&full).map_err(fail)
    }
}

/// Refuses every external URI: for models that must be self-contained (and for fuzzing).
#[derive(Debug, Clone, Copy)]
pub struct NoResources;

impl Resources for NoResources {
    fn read(&self, path: &str) -> Result<Vec<u8>, (PathBuf, std::io::Error)> {
        Err((
            PathBuf::from(path),
            std::io::Error::new(
                std::io::ErrorKind::NotFound,
                "external resources are not available",
            ),
        ))
    }
}

/// A parsed and validated model with its GLB binary chunk, if any.
pub(crate) struct Model<'a> {
    pub root: Root,
    pub blob: Option<&'a [u8]>,
    /// Extensions the model uses that the importer ignores, one note each.
    pub notes: Vec<String>,
}

/// The extensions the importer implements: a model may require these.
pub const SUPPORTED_EXTENSIONS: &[&str] = &[
    "KHR_lights_punctual",
    "KHR_materials_emissive_strength",
    "KHR_materials_unlit",
    "KHR_mesh_quantization",
    "KHR_texture_transform",
    "EXT_texture_webp",
];

/// Whether the model lists `name` in `extensionsUsed`.
pub(crate) fn uses(root: &Root, name: &str) -> bool {
    root.extensions_used.iter().any(|e| e == name)
}

/// Refuses a model that requires an extension the importer lacks (naming it and its place in
/// `extensionsRequired`); notes each used one it will ignore. gltf-json's own check knows only the
/// extensions it parses, so it runs on what is left after this one.
fn check_extensions(ctx: &Ctx, root: &Root) -> Result<Vec<String>, ImportError> {
    for (i, name) in root.extensions_required.iter().enumerate() {
        if !SUPPORTED_EXTENSIONS.contains(&name.as_str()) {
            return Err(ImportError::UnsupportedExtension {
                file: ctx.file.clone(),
                path: format!("extensionsRequired[{i}]"),
                name: name.clone(),
            });
        }
    }
    Ok(root
        .extensions_used
        .iter()
        .enumerate()
        .filter(|(_, name)| !SUPPORTED_EXTENSIONS.contains(&name.as_str()))
        .map(|(i, name)| {
            format!(
                "extensionsUsed[{i}]: {name} is not supported; ignored (optional in this model)"
            )
        })
        .collect())
}

fn u32_at(bytes: &[u8], at: usize) -> Option<u32> {
    let b = bytes.get(at..at.checked_add(4)?)?;
    Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

/// Splits a GLB container into its JSON and optional BIN chunk (glTF 2.0 §4.4). Unknown chunk types
/// after the JSON chunk are skipped, as the specification asks.
fn split_glb<'a>(ctx: &Ctx, bytes: &'a [u8]) -> Result<(&'a [u8], Option<&'a [u8]>), ImportError> {
    let version = u32_at(bytes, 4).ok_or_else(|| ctx.container("truncated GLB header"))?;
    if version != 2 {
        return Err(ctx.container(format!("GLB version {version}, expected 2")));
    }
    let length = u32_at(bytes, 8).ok_or_else(|| ctx.container("truncated GLB header"))? as usize;
    if length < 12 || length > bytes.len() {
        return Err(ctx.container(format!(
            "GLB header declares {length} bytes, the file has {}",
            bytes.len()
        )));
    }
    let bytes = &bytes[..length];
    let mut at = 12;
    let mut json = None;
    let mut bin = None;
    while at < bytes.len() {
        let len = u32_at(bytes, at)
            .ok_or_else(|| ctx.container(format!("truncated chunk header at byte {at}")))?
            as usize;
        let ty = bytes
            .get(at + 4..at + 8)
            .ok_or_else(|| ctx.container(format!("truncated chunk header at byte {at}")))?;
        let data = bytes
            .get(at + 8..)
            .and_then(|rest| rest.get(..len))
            .ok_or_else(|| {
                ctx.container(format!(
                    "chunk at byte {at} declares {len} bytes, only {} follow",
                    bytes.len().saturating_sub(at + 8)
                ))
            })?;
        match (ty, json.is_some()) {
            (b"JSON", false) => json = Some(data),
            (_, false) => {
                return Err(ctx.container(format!("the first chunk (byte {at}) is not JSON")));
            }
            (b"BIN\0", true) if bin.is_none() => bin = Some(data),
            (b"JSON", true) | (b"BIN\0", true) => {
                return Err(ctx.container(format!("a second JSON or BIN chunk at byte {at}")));
            }
            _ => {}
        }
        // Chunks start on 4-byte boundaries.
        at = at + 8 + len.div_ceil(4) * 4;
    }
    let json = json.ok_or_else(|| ctx.container("no JSON chunk"))?;
    Ok((json, bin))
}

/// Parses `.glb` or `.gltf` bytes and validates the document.
pub(crate) fn parse<'a>(ctx: &Ctx, bytes: &'a [u8]) -> Result<Model<'a>, ImportError> {
    let (json, blob) = if bytes.starts_with(b"glTF") {
        split_glb(ctx, bytes)?
    } else {
        (bytes, None)
    };
    let mut root: Root =
        gltf::json::deserialize::from_slice(json).map_err(|source| ImportError::Json {
            file: ctx.file.clone(),
            source,
        })?;
    // gltf-json's validation indexes the accessor of every POSITION attribute without a bounds check:
    // catch out-of-range ones first, so validation cannot panic.
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, prim) in mesh.primitives.iter().enumerate() {
            for (semantic, index) in &prim.attributes {
                if index.value() >= root.accessors.len() {
                    let name = match semantic {
                        gltf::json::validation::Checked::Valid(s) => s.to_string(),
                        gltf::json::validation::Checked::Invalid => "?".into(),
                    };
                    return Err(ctx.invalid(
                        format!("meshes[{m}].primitives[{p}].attributes.{name}"),
                        format!(
                            "accessor index {} is out of range ({} accessors)",
                            index.value(),
                            root.accessors.len()
                        ),
                    ));
                }
            }
        }
    }
    let notes = check_extensions(ctx, &root)?;
    // Checked above; gltf-json would refuse those it does not parse itself.
    let required = std::mem::take(&mut root.extensions_required);
    let mut errors = Vec::new();
    root.validate(&root, gltf::json::Path::new, &mut |path, error| {
        errors.push((path(), error))
    });
    root.extensions_required = required;
    // glTF 2.0 §5.1.1: an accessor without a bufferView (and without sparse values) is all zeros,
    // which gltf-json's validation wrongly reports as missing data; the reader zero-fills it.
    errors.retain(|(path, error)| {
        let p = path.to_string();
        let zero_filled = *error == gltf::json::validation::Error::Missing
            && p.strip_prefix("accessors[")
                .and_then(|rest| rest.strip_suffix("].bufferView"))
                .and_then(|i| i.parse::<usize>().ok())
                .and_then(|i| root.accessors.get(i))
                .is_some_and(|a| a.buffer_view.is_none());
        !zero_filled
    });
    if let Some((path, error)) = errors.first() {
        let more = match errors.len() {
            1 => String::new(),
            n => format!(" (and {} more problem(s))", n - 1),
        };
        return Err(ctx.invalid(json_path(&path.to_string()), format!("{error}{more}")));
    }
    Ok(Model { root, blob, notes })
}

/// A gltf-json validation path with the extension names as the JSON spells them (gltf-json names
/// the fields of its extension structs in camelCase: `extensions.khrLightsPunctual.lights[0]`).
fn json_path(path: &str) -> String {
    [
        ("khrLightsPunctual", "KHR_lights_punctual"),
        (
            "khrMaterialsEmissiveStrength",
            "KHR_materials_emissive_strength",
        ),
        ("khrMaterialsUnlit", "KHR_materials_unlit"),
        ("khrTextureTransform", "KHR_texture_transform"),
    ]
    .iter()
    .fold(path.to_string(), |p, (camel, json)| p.replace(camel, json))
}

/// Decodes `%XX` escapes of a URI; `None` for a malformed escape or a result that is not UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Decodes standard base64 (RFC 4648 §4), padding optional.
fn base64_decode(s: &str) -> Option<Vec<u8>> {
    let s = s.trim_end_matches('=');
    let mut out = Vec::with_capacity(s.len() / 4 * 3 + 3);
    let mut acc = 0u32;
    let mut bits = 0;
    for c in s.bytes() {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            _ => return None,
        };
        acc = (acc << 6) | u32::from(v);
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    // A single leftover sextet cannot come from whole bytes.
    (bits < 6).then_some(out)
}

/// The bytes a URI names: a `data:` URI decoded, or an external resource. `path` is the JSON path
/// of the element holding the URI.
pub(crate) fn read_uri(
    ctx: &Ctx,
    resources: &dyn Resources,
    path: &str,
    uri: &str,
) -> Result<Vec<u8>, ImportError> {
    if let Some(rest) = uri.strip_prefix("data:") {
        let (header, data) = rest
            .split_once(',')
            .ok_or_else(|| ctx.invalid(path, "data URI without a comma"))?;
        return if header.ends_with(";base64") {
            base64_decode(data).ok_or_else(|| ctx.invalid(path, "data URI is not valid base64"))
        } else {
            percent_decode(data)
                .map(String::into_bytes)
                .ok_or_else(|| ctx.invalid(path, "data URI has a bad %-escape"))
        };
    }
    // Anything with a scheme (`http:`, `file:`) is not a relative reference.
    let scheme = uri
        .split_once(':')
        .is_some_and(|(s, _)| !s.is_empty() && !s.contains('/'));
    if scheme || uri.starts_with('/') {
        return Err(ctx.invalid(
            path,
            format!(
                "URI `{uri}` is not relative to the model (only relative paths and data: URIs)"
            ),
        ));
    }
    let decoded = percent_decode(uri)
        .ok_or_else(|| ctx.invalid(path, format!("URI `{uri}` has a bad %-escape")))?;
    resources
        .read(&decoded)
        .map_err(|(resource, source)| ImportError::MissingResource {
            file: ctx.file.clone(),
            path: path.to_string(),
            resource,
            source,
        })
}

/// The bytes of every buffer, each exactly `byteLength` long.
pub(crate) fn load_buffers<'a>(
    ctx: &Ctx,
    model: &Model<'a>,
    resources: &dyn Resources,
) -> Result<Vec<Cow<'a, [u8]>>, ImportError> {
    let mut out = Vec::with_capacity(model.root.buffers.len());
    for (i, b) in model.root.buffers.iter().enumerate() {
        let path = format!("buffers[{i}]");
        let data: Cow<'a, [u8]> = match (&b.uri, model.blob) {
            (Some(uri), _) => Cow::Owned(read_uri(ctx, resources, &format!("{path}.uri"), uri)?),
            (None, Some(blob)) if i == 0 => Cow::Borrowed(blob),
            (None, _) => {
                return Err(ctx.invalid(
                    path,
                    "has no uri and is not the GLB binary chunk (only buffers[0] of a .glb can be)",
                ));
            }
        };
        let want = b.byte_length.0;
        if (data.len() as u64) < want {
            return Err(ctx.invalid(
                path,
                format!(
                    "byteLength is {want} but only {} byte(s) are there",
                    data.len()
                ),
            ));
        }
        out.push(match data {
            Cow::Borrowed(s) => Cow::Borrowed(&s[..want as usize]),
            Cow::Owned(mut v) => {
                v.truncate(want as usize);
                Cow::Owned(v)
            }
        });
    }
    Ok(out)
}

/// The folder external URIs of the model at `file` are relative to.
pub(crate) fn model_folder(file: &Path) -> PathBuf {
    file.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_and_percent_decoding() {
        assert_eq!(base64_decode("TWFu").as_deref(), Some(&b"Man"[..]));
        assert_eq!(base64_decode("TWE=").as_deref(), Some(&b"Ma"[..]));
        assert_eq!(base64_decode("TQ").as_deref(), Some(&b"M"[..]));
        assert_eq!(base64_decode("").as_deref(), Some(&b""[..]));
        assert_eq!(base64_decode("T"), None);
        assert_eq!(base64_decode("T*=="), None);
        assert_eq!(percent_decode("a%20b.bin").as_deref(), Some("a b.bin"));
        assert_eq!(percent_decode("a%2"), None);
        assert_eq!(percent_decode("%zz"), None);
    }

    #[test]
    fn glb_containers_are_checked() {
        let ctx = Ctx {
            file: "m.glb".into(),
        };
        let mut glb = b"glTF".to_vec();
        glb.extend_from_slice(&2u32.to_le_bytes());
        glb.extend_from_slice(&0u32.to_le_bytes());
        let json = br#"{"asset":{"version":"2.0"}}"#;
        let mut body = Vec::new();
        body.extend_from_slice(&(json.len() as u32).to_le_bytes());
        body.extend_from_slice(b"JSON");
        body.extend_from_slice(json);
        glb.extend_from_slice(&body);
        let len = glb.len() as u32;
        glb[8..12].copy_from_slice(&len.to_le_bytes());
        let (j, b) = split_glb(&ctx, &glb).expect("valid");
        assert_eq!((j, b), (&json[..], None));
        for n in 0..glb.len() {
            let mut cut = glb[..n].to_vec();
            if cut.len() >= 12 {
                cut[8..12].copy_from_slice(&(n as u32).to_le_bytes());
            }
            assert!(split_glb(&ctx, &cut).is_err() || n == glb.len(), "{n}");
        }
        let mut small = glb.clone();
        small[8..12].copy_from_slice(&3u32.to_le_bytes());
        assert!(split_glb(&ctx, &small).is_err());
    }
}
