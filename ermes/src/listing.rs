//! Readable one-line descriptions of messages, for log listings (`ultraport replay --dump`) and errors.
//! Bulk data (vertices, texels, payloads) is summarised by size and a checksum, never printed whole.

use crate::message::{Message, PartMessage, SessionMark, TunnelInput};
use crate::scene::{AlphaMode, FogMode, LightDesc, SgMessage, SgNodeDesc, TextureCombine};

fn v3<T: std::fmt::Display>(v: &[T; 3]) -> String {
    format!("({}, {}, {})", v[0], v[1], v[2])
}

fn desc(d: &SgNodeDesc) -> String {
    match d {
        SgNodeDesc::Group { transform } => format!("Group at {}", v3(&transform.translation)),
        SgNodeDesc::Mesh { transform } => format!("Mesh at {}", v3(&transform.translation)),
        SgNodeDesc::Material(m) => {
            let alpha = match m.alpha {
                AlphaMode::Opaque => String::new(),
                AlphaMode::Mask { cutoff } => format!(" alpha mask {cutoff}"),
                AlphaMode::Blend => " alpha blend".into(),
            };
            // The default combination is left out, so listings of single-texture scenes are unchanged.
            let alpha = match m.combine {
                TextureCombine::Modulate => alpha,
                c => format!(" combine {c:?}{alpha}"),
            };
            format!(
                "Material diffuse ({}, {}, {}, {}) shininess {} mode {:?}{alpha}",
                m.diffuse[0], m.diffuse[1], m.diffuse[2], m.diffuse[3], m.shininess, m.apply_mode
            )
        }
        SgNodeDesc::Primitives(p) => {
            let mut crc = crc32fast::Hasher::new();
            for q in &p.positions {
                q.iter().for_each(|x| crc.update(&x.to_le_bytes()));
            }
            p.indices.iter().for_each(|i| crc.update(&i.to_le_bytes()));
            format!(
                "Primitives {} vertices, {} triangles, crc {:08x}",
                p.positions.len(),
                p.indices.len() / 3,
                crc.finalize()
            )
        }
        SgNodeDesc::Texture(t) => {
            let sampler = if t.sampler == crate::scene::SamplerDesc::default() {
                String::new()
            } else {
                format!(", sampler {:?}", t.sampler)
            };
            format!(
                "Texture {}x{}, crc {:08x}{sampler}",
                t.width,
                t.height,
                crc32fast::hash(&t.rgba8)
            )
        }
        SgNodeDesc::Light(LightDesc::Ambient { color }) => format!("Light ambient {}", v3(color)),
        SgNodeDesc::Light(LightDesc::Directional { direction, color }) => {
            format!("Light directional {} colour {}", v3(direction), v3(color))
        }
        SgNodeDesc::Light(LightDesc::Point {
            position,
            color,
            attenuation,
        }) => format!(
            "Light point at {} colour {} attenuation {}",
            v3(position),
            v3(color),
            v3(attenuation)
        ),
        SgNodeDesc::Light(LightDesc::Spot {
            position,
            direction,
            color,
            cutoff_deg,
            exponent,
            attenuation,
        }) => format!(
            "Light spot at {} along {} colour {} cutoff {cutoff_deg} exponent {exponent} attenuation {}",
            v3(position),
            v3(direction),
            v3(color),
            v3(attenuation)
        ),
        SgNodeDesc::Fog(f) => match f.mode {
            FogMode::Linear { start, end } => {
                format!("Fog linear {start}..{end} colour {}", v3(&f.color))
            }
            FogMode::Exp { density } => format!("Fog exp {density} colour {}", v3(&f.color)),
            FogMode::Exp2 { density } => format!("Fog exp2 {density} colour {}", v3(&f.color)),
        },
        SgNodeDesc::ViewTexture(v) => format!(
            "ViewTexture {}x{} of {} sampler {:?}",
            v.width, v.height, v.camera, v.sampler
        ),
        SgNodeDesc::Projector(p) => format!(
            "Projector eye ({:.6}, {:.6}, {:.6}) target ({:.6}, {:.6}, {:.6}) fov {} mode {:?}",
            p.view.eye[0],
            p.view.eye[1],
            p.view.eye[2],
            p.view.target[0],
            p.view.target[1],
            p.view.target[2],
            p.view.fov_y_deg,
            p.apply_mode
        ),
        SgNodeDesc::Shadower(s) => format!(
            "Shadower of {} map {} filter {:?} bias depth {} slope {} normal {}{}{}",
            s.light,
            s.map_size,
            s.filter,
            s.bias.depth,
            s.bias.slope,
            s.bias.normal,
            if s.cascades > 1 {
                format!(" cascades {}", s.cascades)
            } else {
                String::new()
            },
            match s.warp {
                crate::ShadowWarp::Uniform => "",
                crate::ShadowWarp::Lispsm => " LiSPSM",
            }
        ),
        SgNodeDesc::Lighter(l) => format!(
            "Lighter order {} samples {} {:?} {:?} bounces {} max edge {} sky ({}, {}, {}) horizon ({}, {}, {}) ground ({}, {}, {}) environment scale {} seed {}",
            l.order,
            l.samples,
            l.sampling,
            l.transfer,
            l.bounces,
            l.max_edge,
            l.sky[0],
            l.sky[1],
            l.sky[2],
            l.horizon[0],
            l.horizon[1],
            l.horizon[2],
            l.ground[0],
            l.ground[1],
            l.ground[2],
            l.environment_scale,
            l.seed
        ),
        SgNodeDesc::Camera(c) => format!(
            "Camera eye ({:.6}, {:.6}, {:.6}) target ({:.6}, {:.6}, {:.6}) fov {}",
            c.eye[0], c.eye[1], c.eye[2], c.target[0], c.target[1], c.target[2], c.fov_y_deg
        ),
    }
}

/// One line describing a scene-graph message.
pub fn describe_sg(m: &SgMessage) -> String {
    match m {
        SgMessage::CreateSgNode { id, kind } => format!("CreateSgNode {id} {kind:?}"),
        SgMessage::SetSgNode { id, desc: d } => format!("SetSgNode {id} {}", desc(d)),
        SgMessage::InitializeSgNode { id } => format!("InitializeSgNode {id}"),
        SgMessage::AttachSgNodeToSgNode { child, parent } => {
            format!("AttachSgNodeToSgNode {child} -> {parent}")
        }
        SgMessage::DetachSgNode { id } => format!("DetachSgNode {id}"),
        SgMessage::SetSgNodeVisible { id, visible } => format!("SetSgNodeVisible {id} {visible}"),
        SgMessage::DeleteSgNode { id } => format!("DeleteSgNode {id}"),
        SgMessage::SetUltranautView { view: None } => "SetUltranautView none".into(),
        SgMessage::SetUltranautView { view: Some(c) } => format!(
            "SetUltranautView eye ({:.3}, {:.3}, {:.3}) target ({:.3}, {:.3}, {:.3}) fov {:.1}",
            c.eye[0], c.eye[1], c.eye[2], c.target[0], c.target[1], c.target[2], c.fov_y_deg
        ),
    }
}

fn describe_input(input: &TunnelInput) -> String {
    match input {
        TunnelInput::Key { code, pressed } => format!("Input key {code} pressed {pressed}"),
        TunnelInput::Pointer { x, y, buttons } => {
            format!("Input pointer ({x}, {y}) buttons {buttons:#x}")
        }
        TunnelInput::Network { channel, bytes } => {
            format!("Input network channel {channel}, {} bytes", bytes.len())
        }
        TunnelInput::File { path, bytes } => format!("Input file {path:?}, {} bytes", bytes.len()),
    }
}

/// One line describing any message.
pub fn describe(m: &Message) -> String {
    match m {
        Message::Sg(sg) => describe_sg(sg),
        Message::Tick(t) => format!("Tick frame {} time {} s", t.frame, t.time_s),
        Message::User { kind, payload } => {
            format!(
                "User kind {kind}, {} bytes, crc {:08x}",
                payload.len(),
                crc32fast::hash(payload)
            )
        }
        Message::Input(input) => describe_input(input),
        Message::PickRequest { x, y, reply_to } => {
            format!("PickRequest ({x}, {y}) reply to {reply_to}")
        }
        Message::PickReply { x, y, node, tabula } => {
            format!("PickReply ({x}, {y}) node {node:?} tabula {tabula:?}")
        }
        Message::DescribeTabula { tabula, reply_to } => {
            format!("DescribeTabula {tabula:?} reply to {reply_to}")
        }
        Message::TabulaDescription(d) => format!(
            "TabulaDescription {:?}: {}/{} serial {:#x}, {} parameter(s)",
            d.tabula,
            d.legion,
            d.name,
            d.serial,
            d.params.len()
        ),
        Message::Stats(s) => format!(
            "Stats frame {} create {:.6} s render {:.6} s, {} draws, {} triangles",
            s.frame, s.create_s, s.render_s, s.draw_calls, s.triangles
        ),
        Message::Part(p) => match &**p {
            PartMessage::Hello { part } => format!("PartHello from part {part}"),
            PartMessage::Welcome(_) => "PartWelcome".to_string(),
            PartMessage::Host(h) => format!(
                "PartHost instance {} of serial {:#x} under {}",
                h.instance.0, h.serial, h.anchor
            ),
            PartMessage::Tick { tick, eye } => format!(
                "PartTick frame {} time {} s, ultranaut at {eye:?}",
                tick.frame, tick.time_s
            ),
            PartMessage::Sync { step } => format!("PartSync step {step}"),
            PartMessage::Done { part, step } => format!("PartDone part {part} step {step}"),
            PartMessage::Mail {
                from,
                to,
                kind,
                value,
            } => format!("PartMail from tabula#{from} to tabula#{to}: kind {kind} value {value}"),
            PartMessage::End => "PartEnd".to_string(),
        },
        Message::Session(mark) => match &**mark {
            SessionMark::Start {
                channel,
                root,
                width,
                height,
                fps,
                budget,
            } => {
                format!(
                    "SessionStart channel {channel:?} root {root} {width}x{height} at {fps} fps, budget {budget:?}"
                )
            }
            SessionMark::End { frames, scene_hash } => {
                format!("SessionEnd after {frames} frames, scene hash {scene_hash:016x}")
            }
            SessionMark::Join { avatar } => {
                format!(
                    "SessionJoin{}",
                    if *avatar { " with an avatar" } else { "" }
                )
            }
            SessionMark::Joined {
                envelopes, avatar, ..
            } => match avatar {
                Some(a) => format!(
                    "SessionJoined after {envelopes} envelopes as visitor {} (avatar tabula {}, camera {})",
                    a.visitor,
                    a.tabula.0,
                    a.camera.map_or("none".to_string(), |c| c.to_string())
                ),
                None => format!("SessionJoined after {envelopes} envelopes"),
            },
            SessionMark::Visit { visitor } => format!("SessionVisit of visitor {visitor}"),
            SessionMark::Leave { visitor } => format!("SessionLeave of visitor {visitor}"),
            SessionMark::Parts { delegated, parts } => {
                format!(
                    "SessionParts: {} delegated to {parts} parts",
                    delegated.join(", ")
                )
            }
            SessionMark::Hosting { part } => {
                format!("SessionHosting: the log of Nucleus part {part}")
            }
            SessionMark::PartLost { part, instances } => format!(
                "SessionPartLost: part {part} lost, {} cellulae unavailable",
                instances.len()
            ),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{FogDesc, NodeId};

    fn set(desc: SgNodeDesc) -> String {
        describe_sg(&SgMessage::SetSgNode {
            id: NodeId(3),
            desc: Box::new(desc),
        })
    }

    #[test]
    fn point_spot_and_fog_are_listed_in_full() {
        let point = set(SgNodeDesc::Light(LightDesc::Point {
            position: [1.0, 2.0, 3.0],
            color: [0.5; 3],
            attenuation: [1.0, 0.0, 0.25],
        }));
        assert_eq!(
            point,
            "SetSgNode node#3 Light point at (1, 2, 3) colour (0.5, 0.5, 0.5) attenuation (1, 0, 0.25)"
        );
        let spot = set(SgNodeDesc::Light(LightDesc::Spot {
            position: [0.0; 3],
            direction: [0.0, 0.0, -1.0],
            color: [1.0; 3],
            cutoff_deg: 30.0,
            exponent: 2.0,
            attenuation: [1.0, 0.0, 0.0],
        }));
        assert_eq!(
            spot,
            "SetSgNode node#3 Light spot at (0, 0, 0) along (0, 0, -1) colour (1, 1, 1) cutoff 30 \
             exponent 2 attenuation (1, 0, 0)"
        );
        let fog = set(SgNodeDesc::Fog(FogDesc {
            mode: FogMode::Exp { density: 0.5 },
            color: [0.25; 3],
        }));
        assert_eq!(
            fog,
            "SetSgNode node#3 Fog exp 0.5 colour (0.25, 0.25, 0.25)"
        );
    }
}
