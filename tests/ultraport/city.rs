//! Channel 5, the city of parametric tabulae (`channels/005-city`): its legion builds, every tabula
//! of every channel passes `carmina check` (which now finds `ali.h` and the legion's header, as the Nucleus does) and a
//! broken one does not; the city plays its reference frames at morning and at night (lamps lit, cars
//! moved); and one car archetype instanced with different paint and wear parameters renders
//! different colours.

use std::path::Path;

use crate::playback::FRAME_THRESHOLDS;
use crate::support::image_compare::check_image;
use crate::support::{copy_tree, root, run_ok, scratch, text, ultraport};

#[test]
fn every_tabula_of_every_channel_passes_carmina_check_and_a_broken_one_fails() {
    let mut checked = 0;
    for channel in std::fs::read_dir(root().join("channels")).expect("channels") {
        let channel = channel.expect("entry").path();
        for legion in std::fs::read_dir(&channel).expect("channel").flatten() {
            if !legion.path().is_dir() {
                continue;
            }
            for file in std::fs::read_dir(legion.path()).expect("legion").flatten() {
                let path = file.path();
                if path.extension().is_some_and(|e| e == "c") {
                    run_ok(&["carmina", "check", &path.to_string_lossy()], &[]);
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 22, "only {checked} tabulae checked");
    // The city's legion builds into a store, every tabula of it stored.
    let store = scratch("city-legion").join("city.redb");
    let built = run_ok(
        &[
            "legion",
            "build",
            "channels/005-city",
            "--db",
            &store.to_string_lossy(),
        ],
        &[],
    );
    for name in [
        "Arch", "Building", "Car", "City", "District", "Lamp", "Leaves", "Portico", "Solid",
        "Terrain", "Tree",
    ] {
        assert!(
            built.contains(&format!("city/{name}")),
            "{name} not built: {built}"
        );
    }
    // A city tabula with a misspelt ALI call: exit status 2, the file and line named.
    let dir = scratch("city-check");
    copy_tree(&root().join("channels/005-city"), &dir);
    let car = dir.join("city/Car.c");
    let src = std::fs::read_to_string(&car).expect("Car.c");
    std::fs::write(
        &car,
        src.replace("ALI_CellulaMoveTo(lane", "ALI_CellulaMoveTu(lane"),
    )
    .expect("write");
    let out = ultraport(&["carmina", "check", &car.to_string_lossy()], &[]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("Car.c:") && err.contains("ALI_CellulaMoveTu"),
        "{err}"
    );
}

/// Plays frame `frame` of the channel in `channel` (the frames before are played, not rendered)
/// into `out`; returns the image.
fn city_frame(channel: &Path, frame: u64, out: &Path) -> image::RgbaImage {
    let f = frame.to_string();
    run_ok(
        &[
            "play",
            &channel.to_string_lossy(),
            "--from",
            &f,
            "--to",
            &f,
            "--out",
            &out.to_string_lossy(),
        ],
        &[],
    );
    image::open(out.join(format!("frame-{frame:04}.png")))
        .expect("frame")
        .to_rgba8()
}

#[test]
fn channel_005_city_renders_its_reference_frames_by_day_and_by_night() {
    let out = scratch("play-005");
    let channel = root().join("channels/005-city");
    let mut failures = Vec::new();
    for frame in [0u64, 75] {
        let img = city_frame(&channel, frame, &out);
        assert_eq!(img.dimensions(), (640, 360));
        let reference = root().join(format!("tests/reference/005-city/frame-{frame:04}.png"));
        match check_image(&img, &reference, FRAME_THRESHOLDS) {
            Ok(s) => eprintln!("frame {frame}: FLIP mean {:.5}, p99 {:.5}", s.mean, s.p99),
            Err(e) => failures.push(e),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A root tabula that parks three cars of the city's archetype side by side under a camera looking
/// down: red, blue, and the same blue worn to grey.
const CARS: &str = r#"
#include "ali.h"
#include "city.h"

void car(f64 x, f64 r, f64 g, f64 b, int wear)
{
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_red, r);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_green, g);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_blue, b);
    ALI_SetTabulaParamInt(UM_PARAM_city_Car_wear, wear);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_speed, 0.0);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_start, x);
    ALI_InstanceTranslatedCellula(UM_TAB_city_Car, false, x, 0, 0);
}

void _new_()
{
    u32 sky, sun, cam;
    sky = ALI_SgCreateNode(UM_SG_LIGHT);
    ALI_SgLightAmbient(sky, 0.3, 0.3, 0.3);
    ALI_SgInitialize(sky);
    ALI_SgAttach(sky, UM_SG_ROOT);
    sun = ALI_SgCreateNode(UM_SG_LIGHT);
    ALI_SgLightDirectional(sun, 0.0, 0.0, -1.0, 0.7, 0.7, 0.7);
    ALI_SgInitialize(sun);
    ALI_SgAttach(sun, UM_SG_ROOT);
    cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 0.0, -0.1, 30.0, 0.0, 0.0, 0.0, 40.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
    car(-6.0, 0.8, 0.1, 0.1, 0);
    car(0.0, 0.1, 0.25, 0.8, 0);
    car(6.0, 0.1, 0.25, 0.8, 9);
}
"#;

#[test]
fn one_car_archetype_renders_the_colours_and_wear_it_is_given() {
    let dir = scratch("city-cars");
    copy_tree(&root().join("channels/005-city"), &dir);
    std::fs::write(dir.join("city/Cars.c"), CARS).expect("write");
    let toml = std::fs::read_to_string(dir.join("channel.toml")).expect("toml");
    std::fs::write(
        dir.join("channel.toml"),
        toml.replace("root = \"city/City\"", "root = \"city/Cars\""),
    )
    .expect("write");
    let img = city_frame(&dir, 0, &dir.join("out"));
    // The hood of each car (1.5 m ahead of its centre, in front of the cabin), averaged over 5x5
    // pixels: the camera sees 2·30·tan(20°) m over 360 rows, centred on the origin.
    let metres_per_px = 2.0 * 30.0 * 20f64.to_radians().tan() / 360.0;
    let hood = |x: f64| -> [f64; 3] {
        let px = (320.0 + (x + 1.5) / metres_per_px).round() as u32;
        let mut sum = [0.0; 3];
        for dy in 0..5 {
            for dx in 0..5 {
                let p = img.get_pixel(px + dx - 2, 180 + dy - 2).0;
                for k in 0..3 {
                    sum[k] += f64::from(p[k]) / 25.0;
                }
            }
        }
        sum
    };
    let (red, blue, worn) = (hood(-6.0), hood(0.0), hood(6.0));
    assert!(
        red[0] > 2.0 * red[1] && red[0] > 2.0 * red[2],
        "red car: {red:?}"
    );
    assert!(blue[2] > 2.0 * blue[0], "blue car: {blue:?}");
    assert!(
        worn[2] > worn[0] && worn[2] < 1.3 * worn[0],
        "worn blue car should be nearly grey: {worn:?}"
    );
}

#[test]
fn a_district_under_a_small_budget_stays_within_it_every_frame() {
    // 20 x 20 blocks (1 600 buildings, about 6 500 cellulae) under 60 000 triangles: far fewer than
    // all their windows need, so two-pass generation has to choose; the summary's worst frame must
    // still be within the budget, and the budget must bind (it is not a test of an idle budget).
    let dir = scratch("city-district");
    copy_tree(&root().join("channels/005-city"), &dir);
    let district = dir.join("city/District.c");
    let src = std::fs::read_to_string(&district).expect("District.c");
    std::fs::write(
        &district,
        src.replace(
            "UM_PARAM_city_City_blocks, 50",
            "UM_PARAM_city_City_blocks, 20",
        ),
    )
    .expect("write");
    let toml = std::fs::read_to_string(dir.join("channel.toml")).expect("toml");
    let toml = toml
        .replace("root = \"city/City\"", "root = \"city/District\"")
        .replace("triangles = 400000", "triangles = 60000");
    std::fs::write(dir.join("channel.toml"), toml).expect("write");
    let out = ultraport(
        &[
            "play",
            &dir.to_string_lossy(),
            "--frames",
            "3",
            "--size",
            "96x54",
            "--out",
            &dir.join("out").to_string_lossy(),
        ],
        &[],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    // "generation budget use mean M%, worst W% (triangles, frame K)"
    let line = err
        .split("generation budget use")
        .nth(1)
        .unwrap_or_else(|| panic!("no budget use in {err}"));
    let use_of = |key: &str| -> f64 {
        let at = line
            .find(key)
            .unwrap_or_else(|| panic!("no `{key}` in {line}"));
        let rest = &line[at + key.len()..];
        let end = rest.find('%').expect("a percentage");
        rest[..end].trim().parse().expect("a number")
    };
    let (mean, worst) = (use_of("mean"), use_of("worst"));
    assert!(worst <= 100.0, "over budget: {err}");
    assert!(mean >= 90.0, "the budget did not bind: {err}");
}

/// Indirect multi-draws (runs of batches sharing a pipeline, a material and a geometry slab as one
/// `multi_draw_indexed_indirect`) draw the city, with its hundreds of meshes and materials,
/// alpha-masked leaves and shadow maps, exactly as batch-by-batch draws do, frame after frame as
/// the cars drive; and they take far fewer commands.
#[test]
fn indirect_multi_draws_draw_the_city_as_direct_draws_do() {
    use specus::{Gpu, RenderSettings, Renderer};
    let channel = nucleus::Channel::load(&root().join("channels/005-city")).expect("channel");
    let probe = nucleus::generation::MachineProbe::host();
    let (mut session, _, startup) =
        ultraport::session::Session::start(channel, &probe).expect("start");
    session.apply(None, &startup).expect("startup");
    let gpu = Gpu::headless().expect("a GPU adapter (install mesa-vulkan-drivers)");
    let settings = RenderSettings::new(320, 180);
    let mut indirect = Renderer::with_settings(&gpu, settings).expect("renderer");
    let direct_settings = RenderSettings {
        indirect_draws: false,
        ..settings
    };
    let mut direct = Renderer::with_settings(&gpu, direct_settings).expect("renderer");
    for frame in 0..3 {
        let produced = session.tick(session.tick_for(frame)).expect("tick");
        session.apply(Some(frame), &produced).expect("apply");
        let a = indirect
            .render(&gpu, &session.scene)
            .expect("indirect frame");
        let b = direct.render(&gpu, &session.scene).expect("direct frame");
        let (sa, sb) = (indirect.stats(), direct.stats());
        assert_eq!((sa.draws, sa.shadow_draws), (sb.draws, sb.shadow_draws));
        assert_eq!(
            (sb.draw_commands, sb.shadow_draw_commands),
            (sb.draws, sb.shadow_draws),
            "direct: a command per batch"
        );
        assert!(sa.draws > 100 && sa.shadow_draws > 100, "{sa:?}");
        assert!(
            sa.draw_commands < sa.draws && 10 * sa.shadow_draw_commands < sa.shadow_draws,
            "indirect: runs of batches ({sa:?})"
        );
        assert!(a == b, "frame {frame}: indirect and direct draws differ");
    }
}
