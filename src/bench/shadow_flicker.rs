//! The surface flicker of `ultraport bench shadows`: whether the shadow state shown at a surface
//! point changed between two frames of a moving camera over a static scene, found by projecting
//! the point seen at a pixel of the later frame into the earlier one.
//!
//! Comparing the same pixel of two frames ([`super::shadows`]' `flicker_pct`) also counts a shown
//! edge that holds still on the surface a little off the true edge: pixel centres cross it at other
//! frames than they cross the true one. Following the surface point instead counts what a viewer
//! sees as shimmer: a state that changes on the surface itself (acne crawling, a cascade or warp
//! refitted, texels swimming as the light frustum moves).

use ermes::CameraDesc;
use glam::DVec3;

use super::shadows::{PixelTruth, ViewBasis, pixel_ray};

/// Where camera `cam` sees world point `p`: continuous pixel coordinates (pixel centres at
/// `i + 0.5`) and the distance from the eye; `None` behind the eye.
pub(super) fn project(cam: &CameraDesc, (w, h): (u32, u32), p: DVec3) -> Option<(f64, f64, f64)> {
    let v = ViewBasis::of(cam, (w, h));
    let d = p - v.eye;
    let z = d.dot(v.forward);
    if z <= 0.0 {
        return None;
    }
    let nx = d.dot(v.side) / (z * v.tan_x);
    let ny = d.dot(v.up) / (z * v.tan_y);
    Some((
        (nx + 1.0) * 0.5 * f64::from(w),
        (1.0 - ny) * 0.5 * f64::from(h),
        d.length(),
    ))
}

/// Whether the surface point seen at pixel `i` of frame `now` changed its shown state since frame
/// `before`: the point is projected into the earlier frame and compared with the nearest earlier
/// pixel. The 2x2 earlier pixels around the point that saw the same surface (depth within 1 %)
/// must all share the point's true state; `None` when none saw the point, or when the truth
/// changes within them (a true edge passes there). A shown edge that holds still on the surface
/// off the true one still counts where it passes between the point and the nearest pixel centre
/// (about a quarter of a pixel per frame along its length), which is this measure's floor.
pub(super) fn surface_flicker(
    cams: (&CameraDesc, &CameraDesc),
    size: (u32, u32),
    i: usize,
    now: (bool, &PixelTruth),
    before_shown: &[Option<bool>],
    before_truth: &[Option<PixelTruth>],
) -> Option<bool> {
    let (w, h) = size;
    let (x, y) = ((i % w as usize) as u32, (i / w as usize) as u32);
    let (before, cam) = cams;
    let p = DVec3::from(cam.eye) + pixel_ray(cam, size, x, y) * f64::from(now.1.t);
    let (px, py, dist) = project(before, size, p)?;
    let (x0, y0) = ((px - 0.5).floor(), (py - 0.5).floor());
    // The nearest corner seen, by squared distance to the point.
    let mut nearest: Option<(f64, bool)> = None;
    for (dx, dy) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)] {
        let (cx, cy) = (x0 + dx, y0 + dy);
        if cx < 0.0 || cy < 0.0 || cx >= f64::from(w) || cy >= f64::from(h) {
            continue;
        }
        let j = cy as usize * w as usize + cx as usize;
        let (Some(tj), Some(shown)) = (before_truth[j], before_shown[j]) else {
            continue;
        };
        if (f64::from(tj.t) - dist).abs() > 0.01 * dist {
            continue;
        }
        if tj.lit != now.1.lit {
            return None;
        }
        let d2 = (cx + 0.5 - px).powi(2) + (cy + 0.5 - py).powi(2);
        if nearest.is_none_or(|(best, _)| d2 < best) {
            nearest = Some((d2, shown));
        }
    }
    nearest.map(|(_, shown)| shown != now.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SIZE: (u32, u32) = (160, 90);

    /// A camera 10 m above the plane z = 0 at `x`, looking down and ahead along +y.
    fn camera(x: f64) -> CameraDesc {
        CameraDesc {
            eye: [x, 0.0, 10.0],
            target: [x, 20.0, 0.0],
            up: [0.0, 0.0, 1.0],
            fov_y_deg: 50.0,
            near: 0.1,
            far: 100.0,
        }
    }

    /// Per pixel: the truth (lit left of `true_edge` in x) and the shown state (lit left of
    /// `shown_edge`) of the plane z = 0 seen by `cam`.
    fn frame(cam: &CameraDesc, true_edge: f64, shown_edge: f64) -> FramePixels {
        let eye = DVec3::from(cam.eye);
        let mut truth = vec![None; (SIZE.0 * SIZE.1) as usize];
        let mut shown = vec![None; truth.len()];
        for y in 0..SIZE.1 {
            for x in 0..SIZE.0 {
                let d = pixel_ray(cam, SIZE, x, y);
                if d.z >= 0.0 {
                    continue;
                }
                let t = -eye.z / d.z;
                let p = eye + d * t;
                let i = (y * SIZE.0 + x) as usize;
                truth[i] = Some(PixelTruth {
                    mid: 0.5,
                    t: t as f32,
                    lit: p.x < true_edge,
                });
                shown[i] = Some(p.x < shown_edge);
            }
        }
        (truth, shown)
    }

    type FramePixels = (Vec<Option<PixelTruth>>, Vec<Option<bool>>);

    /// Surface points that changed state from frame `a` to frame `b`, and points compared.
    fn count(cams: (&CameraDesc, &CameraDesc), a: &FramePixels, b: &FramePixels) -> (u32, u32) {
        let (mut changed, mut seen) = (0, 0);
        for (i, (t, s)) in b.0.iter().zip(&b.1).enumerate() {
            let (Some(t), Some(s)) = (t, s) else { continue };
            if let Some(f) = surface_flicker(cams, SIZE, i, (*s, t), &a.1, &a.0) {
                seen += 1;
                changed += u32::from(f);
            }
        }
        (changed, seen)
    }

    #[test]
    fn projecting_a_pixel_rays_point_gives_back_the_pixel_centre() {
        let cam = camera(3.0);
        for (x, y) in [(0, 0), (17, 40), (159, 89), (80, 45)] {
            let p = DVec3::from(cam.eye) + pixel_ray(&cam, SIZE, x, y) * 7.5;
            let (px, py, d) = project(&cam, SIZE, p).expect("in front");
            assert!((px - (f64::from(x) + 0.5)).abs() < 1e-9, "{x} {y}: {px}");
            assert!((py - (f64::from(y) + 0.5)).abs() < 1e-9, "{x} {y}: {py}");
            assert!((d - 7.5).abs() < 1e-9);
        }
        assert!(project(&cam, SIZE, DVec3::new(3.0, -5.0, 10.0)).is_none());
    }

    /// A shown edge 0.4 m off the true one that holds still on the surface while the camera moves
    /// 0.3 m sideways counts only at the measure's floor, where pixel centres straddle it (32 of the
    /// about 90 rows it crosses); the same edge jumping 1 m between the frames (about four pixels
    /// there) counts along its swept band (387); the true edge itself is never blamed.
    #[test]
    fn a_still_edge_off_the_truth_is_not_flicker_and_a_moving_one_is() {
        let (c0, c1) = (camera(0.0), camera(0.3));
        let still = count((&c0, &c1), &frame(&c0, 0.0, 0.4), &frame(&c1, 0.0, 0.4));
        let jumping = count((&c0, &c1), &frame(&c0, 0.0, 0.4), &frame(&c1, 0.0, 1.4));
        let truth = count((&c0, &c1), &frame(&c0, 0.0, 0.0), &frame(&c1, 0.0, 0.0));
        assert!(
            still.1 > 10_000 && jumping.1 == still.1,
            "{still:?} {jumping:?}"
        );
        assert_eq!(truth.0, 0);
        // The edge crosses all 90 rows.
        assert!(still.0 < 90, "a still edge: {still:?}");
        assert!(jumping.0 > 3 * 90, "a jumping edge: {jumping:?}");
    }
}
