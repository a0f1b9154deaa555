//! The ALI calls of the 2D drawing API for procedural textures (`ALI_Canvas*`,
//! `ALI_SgTextureFromCanvas`): argument decoding and checks; the drawing itself is in
//! [`crate::canvas`]. Their signatures are in [`crate::ali::ALI_FUNCTIONS`] with the others.

use ermes::SgNodeDesc;
use psaltria::Value;

use crate::ali::{AliCall, AliFn, f, u};
use crate::canvas::color;

impl AliCall<'_> {
    /// Runs one `ALI_Canvas*` function or `ALI_SgTextureFromCanvas`.
    pub(crate) fn canvas_call(&mut self, function: AliFn, a: &[Value]) -> Result<Value, String> {
        let owner = self.caller;
        let fs =
            |from: usize, n: usize| -> Vec<f64> { (from..from + n).map(|i| f(a, i)).collect() };
        let rgba = |from: usize| -> Result<tiny_skia::Color, String> {
            let v = fs(from, 4);
            color([v[0], v[1], v[2], v[3]])
        };
        let canvases = &mut self.state.canvases;
        match function {
            AliFn::CanvasCreate => {
                return canvases.create(owner, u(a, 0), u(a, 1)).map(Value::U32);
            }
            AliFn::CanvasDelete => canvases.delete(owner, u(a, 0))?,
            AliFn::CanvasFill => canvases.get(owner, u(a, 0))?.fill(rgba(1)?),
            AliFn::CanvasRect => {
                let r = fs(1, 4);
                canvases
                    .get(owner, u(a, 0))?
                    .rect([r[0], r[1], r[2], r[3]], rgba(5)?)?;
            }
            AliFn::CanvasMoveTo => canvases.get(owner, u(a, 0))?.move_to([f(a, 1), f(a, 2)])?,
            AliFn::CanvasLineTo => canvases.get(owner, u(a, 0))?.line_to([f(a, 1), f(a, 2)])?,
            AliFn::CanvasCubicTo => {
                let p = fs(1, 6);
                canvases
                    .get(owner, u(a, 0))?
                    .cubic_to([p[0], p[1], p[2], p[3], p[4], p[5]])?;
            }
            AliFn::CanvasClose => canvases.get(owner, u(a, 0))?.close(),
            AliFn::CanvasFillPath => canvases.get(owner, u(a, 0))?.fill_path(rgba(1)?)?,
            AliFn::CanvasStrokePath => {
                canvases
                    .get(owner, u(a, 0))?
                    .stroke_path(f(a, 1), rgba(2)?)?;
            }
            AliFn::CanvasGradientStop => canvases.get(owner, u(a, 0))?.stop(f(a, 1), rgba(2)?)?,
            AliFn::CanvasRadialGradient => {
                let v = fs(1, 7);
                canvases.get(owner, u(a, 0))?.radial(
                    [v[0], v[1]],
                    v[2],
                    [v[3], v[4], v[5], v[6]],
                )?;
            }
            AliFn::SgTextureFromCanvas => {
                let tex = canvases.get(owner, u(a, 1))?.texture();
                match self.desc(u(a, 0))? {
                    SgNodeDesc::Texture(t) => *t = tex,
                    other => {
                        return Err(format!(
                            "expected a texture node, found a {:?} node",
                            other.kind()
                        ));
                    }
                }
            }
            other => return Err(format!("{other:?} is not a canvas function")),
        }
        Ok(Value::Void)
    }
}
