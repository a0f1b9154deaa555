//! Visitors of a served world: `_visitor_` makes each an avatar, the world's tunnel input never
//! reaches an avatar, a visitor's reaches its avatar alone, and leaving deletes it.

use ermes::{InstanceId, SgMessage, SgNodeDesc, TunnelInput};
use nucleus::NucleusError;

use super::{channel, sg, start};

const KEY_W: TunnelInput = TunnelInput::Key {
    code: 87,
    pressed: true,
};

/// The world's camera at x = 0 on the root, moved 1 m by W; visitors stand at y = their number.
const ROOT: &str = r#"
#include "ali.h"
#include "lib.h"
u32 cam;
f64 x = 0;
void look() {
    ALI_SgCamera(cam, x, 0, 2, x + 1, 0, 2, 60.0);
    ALI_SgInitialize(cam);
}
void _new_() {
    cam = ALI_SgCreateNode(UM_SG_CAMERA);
    look();
    ALI_SgAttach(cam, UM_SG_ROOT);
}
void _key_(u32 code, u32 pressed) {
    if (code == 87 && pressed) { x = x + 1.0; look(); }
}
void _visitor_(u32 visitor) {
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, visitor);
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Avatar, false, 0, visitor, 0);
}
"#;

/// An avatar: a camera in its cellula that W moves 1 m along x (eye at x + 100 per step).
const AVATAR: &str = r#"
#include "ali.h"
u32 cam;
f64 x = 0;
void look() {
    ALI_SgCamera(cam, x, 0, 1, x + 1, 0, 1, 60.0);
    ALI_SgInitialize(cam);
}
void _new_() {
    cam = ALI_SgCreateNode(UM_SG_CAMERA);
    look();
    ALI_SgAttach(cam, UM_SG_CELLULA);
}
void _key_(u32 code, u32 pressed) {
    if (code == 87 && pressed) { x = x + 100.0; look(); }
}
"#;

/// The cameras a batch of messages re-aims, with their eye's x.
fn aimed(msgs: &[SgMessage]) -> Vec<(ermes::NodeId, f64)> {
    msgs.iter()
        .filter_map(|m| match m {
            SgMessage::SetSgNode { id, desc } => match &**desc {
                SgNodeDesc::Camera(c) => Some((*id, c.eye[0])),
                _ => None,
            },
            _ => None,
        })
        .collect()
}

#[test]
fn each_visitor_gets_an_avatar_that_only_its_own_input_moves() {
    let files = [("Root.c", ROOT), ("Avatar.c", AVATAR)];
    let mut n = start(channel("visitors", &files)).expect("start");
    let world_camera = aimed(&sg(&mut n))[0].0;
    let ann = n.visit(1).expect("visit").expect("an avatar for Ann");
    let made = sg(&mut n);
    let ann_camera = ann.camera.expect("Ann's camera");
    assert!(aimed(&made).contains(&(ann_camera, 0.0)), "{made:?}");
    let bob = n.visit(2).expect("visit").expect("an avatar for Bob");
    sg(&mut n);
    assert_ne!(ann.tabula, bob.tabula);
    assert_ne!(bob.camera, ann.camera);
    // The world's keyboard moves the world's camera, no avatar.
    n.input(KEY_W).expect("the world's key");
    assert_eq!(aimed(&sg(&mut n)), vec![(world_camera, 1.0)]);
    // A visitor's key moves its own avatar and nothing else.
    n.input_to(bob.tabula, KEY_W).expect("Bob's key");
    assert_eq!(aimed(&sg(&mut n)), vec![(bob.camera.expect("cam"), 100.0)]);
    // Input for what is no avatar (the root, the first instance; an unknown one) is refused.
    for other in [InstanceId(0), InstanceId(999)] {
        assert!(matches!(
            n.input_to(other, KEY_W),
            Err(NucleusError::NotAnAvatar(id)) if id == other
        ));
    }
    assert!(sg(&mut n).is_empty());
    // Ann leaves: her avatar's nodes go, her input is refused, and she cannot leave twice.
    assert!(n.leave(1).expect("leave"));
    let gone = sg(&mut n);
    assert!(
        gone.iter()
            .any(|m| matches!(m, SgMessage::DeleteSgNode { .. })),
        "{gone:?}"
    );
    assert!(matches!(
        n.input_to(ann.tabula, KEY_W),
        Err(NucleusError::NotAnAvatar(_))
    ));
    assert!(!n.leave(1).expect("leave again"));
    // Bob is still there and still moves.
    n.input_to(bob.tabula, KEY_W).expect("Bob's key");
    assert_eq!(aimed(&sg(&mut n)), vec![(bob.camera.expect("cam"), 200.0)]);
}

#[test]
fn a_world_without_visitor_handlers_makes_no_avatar() {
    let root = r#"
#include "ali.h"
void _new_() {
    u32 cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 0, 0, 2, 1, 0, 2, 60.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
}
"#;
    let mut n = start(channel("no-visitors", &[("Root.c", root)])).expect("start");
    sg(&mut n);
    let before = n.instance_count();
    assert_eq!(n.visit(1).expect("visit"), None);
    assert_eq!(n.instance_count(), before);
    assert!(sg(&mut n).is_empty());
}
