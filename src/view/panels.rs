//! The viewer's egui panels: the channel list, the camera, the performance overlay (frame time and
//! the two time-base processes with overruns, the generation budget spent against the budget,
//! cellulae, triangles, draw calls, GPU memory, a plot of the last frame times), the inspector of the
//! last tabula clicked, and the world itself, which takes clicks (inspect) and drags (look).

use ermes::TabulaDescription;

use super::catalogue::ChannelEntry;
use super::display::GpuMemory;

/// The period the time base aims at (50 Hz), ms.
pub const PERIOD_MS: f32 = 20.0;
/// Frame times kept for the plot.
pub const HISTORY: usize = 240;

/// What the panels show this frame.
pub struct PanelView<'a> {
    pub title: &'a str,
    pub frame: u64,
    pub channels: &'a [ChannelEntry],
    pub current: Option<usize>,
    pub problems: &'a [String],
    pub recording: bool,
    pub frame_ms: &'a [f32],
    pub tick_ms: f32,
    pub render_ms: f32,
    pub stats: specus::render::RenderStats,
    pub cellulae: usize,
    /// The generation budget of the last pass and what it spent (triangles, texture bytes,
    /// instructions, audio channels).
    pub budget: ([u64; 4], [u64; 4]),
    pub memory: GpuMemory,
    pub flying: bool,
    pub returning: bool,
    pub speed: Option<f64>,
    pub inspected: Option<&'a Result<TabulaDescription, String>>,
    pub status: &'a str,
    /// The world's image size (for mapping clicks to its pixels).
    pub world_size: (u32, u32),
    pub overrides: specus::ViewOverrides,
    /// Whether the GPU can draw the wireframe view.
    pub has_wireframe: bool,
}

/// What the user asked for this frame.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Actions {
    pub switch_to: Option<usize>,
    pub toggle_camera: bool,
    /// A click on the world, in the world image's pixels.
    pub click: Option<(u32, u32)>,
    /// A drag on the world, in points (x right, y down).
    pub drag: (f32, f32),
    /// The world's area in physical pixels (the renderer follows it).
    pub world_area: (u32, u32),
    pub close_inspector: bool,
    /// New render overrides (the toggles changed).
    pub overrides: Option<specus::ViewOverrides>,
}

/// Lays out every panel; returns what was asked.
pub fn draw(ui: &mut egui::Ui, v: &PanelView<'_>, world: Option<&egui::TextureHandle>) -> Actions {
    let mut actions = Actions::default();
    egui::Panel::right("ultraport")
        .resizable(false)
        .exact_size(300.0)
        .show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                ui.heading(v.title);
                ui.label(format!("frame {}", v.frame));
                if !v.status.is_empty() {
                    ui.colored_label(egui::Color32::YELLOW, v.status);
                }
                channels(ui, v, &mut actions);
                camera(ui, v, &mut actions);
                toggles(ui, v, &mut actions);
                performance(ui, v);
                inspector(ui, v, &mut actions);
                ui.separator();
                ui.label("Tab: take the camera / back to the path");
                ui.label("flying: W A S D, E up, Q down, Shift faster, drag to look");
                ui.label("other keys go to the tabulae (channel 3: W A S D)");
                ui.label("click: inspect   F12: screenshot   Esc: quit");
            });
        });
    egui::CentralPanel::default().show(ui, |ui| {
        let avail = ui.available_size();
        let ppp = ui.ctx().pixels_per_point();
        actions.world_area = (
            (avail.x * ppp).max(1.0) as u32,
            (avail.y * ppp).max(1.0) as u32,
        );
        let Some(t) = world else {
            return;
        };
        let (w, h) = v.world_size;
        let aspect = w as f32 / h as f32;
        let width = avail.x.min(avail.y * aspect);
        let image = egui::Image::new((t.id(), egui::vec2(width, width / aspect)))
            .sense(egui::Sense::click_and_drag());
        let response = ui.add(image);
        if response.dragged() {
            let d = response.drag_delta();
            actions.drag = (d.x, d.y);
        }
        if response.clicked()
            && let Some(p) = response.interact_pointer_pos()
        {
            let r = response.rect;
            let fx = ((p.x - r.left()) / r.width()).clamp(0.0, 0.9999);
            let fy = ((p.y - r.top()) / r.height()).clamp(0.0, 0.9999);
            actions.click = Some(((fx * w as f32) as u32, (fy * h as f32) as u32));
        }
    });
    actions
}

fn channels(ui: &mut egui::Ui, v: &PanelView<'_>, actions: &mut Actions) {
    egui::CollapsingHeader::new("Channels")
        .default_open(true)
        .show(ui, |ui| {
            for (i, c) in v.channels.iter().enumerate() {
                let text = format!("{:>3}  {}  ({})", c.number, c.title, c.origin());
                let chosen = v.current == Some(i);
                let button = ui.add_enabled(
                    !v.recording || chosen,
                    egui::Button::selectable(chosen, text).truncate(),
                );
                if button.clicked() && !chosen {
                    actions.switch_to = Some(i);
                }
            }
            if v.recording {
                ui.label("(recording: the channel stays until the viewer quits)");
            }
            for p in v.problems {
                ui.colored_label(egui::Color32::LIGHT_RED, p);
            }
        });
}

fn camera(ui: &mut egui::Ui, v: &PanelView<'_>, actions: &mut Actions) {
    egui::CollapsingHeader::new("Camera")
        .default_open(true)
        .show(ui, |ui| {
            let label = match (v.flying, v.returning) {
                (false, _) => "Take the camera (Tab)",
                (true, false) => "Back to the path (Tab)",
                (true, true) => "Returning…",
            };
            if ui
                .add_enabled(!v.returning, egui::Button::new(label))
                .clicked()
            {
                actions.toggle_camera = true;
            }
            if let Some(s) = v.speed {
                ui.label(format!(
                    "speed {} /s (the distance to the nearest surface)",
                    metres(s)
                ));
            }
        });
}

/// The shadow techniques the toggles offer, with their filters.
fn techniques() -> [(&'static str, Option<ermes::ShadowFilter>); 5] {
    use ermes::{BlurParams, GradientParams, ShadowFilter};
    [
        ("simple (seed D3)", Some(ShadowFilter::Simple)),
        ("PCF 3x3", Some(ShadowFilter::Pcf { radius: 1 })),
        ("PCF 5x5", Some(ShadowFilter::Pcf { radius: 2 })),
        (
            "gradient + blur (seed D6–D8)",
            Some(ShadowFilter::Gradient {
                params: GradientParams::default(),
                blur: BlurParams::default(),
            }),
        ),
        ("LiSPSM + PCF 3x3 (sun)", None),
    ]
}

fn toggles(ui: &mut egui::Ui, v: &PanelView<'_>, actions: &mut Actions) {
    use specus::{ShadowOverride, ShadowTechnique};
    egui::CollapsingHeader::new("Rendering")
        .default_open(false)
        .show(ui, |ui| {
            let mut o = v.overrides;
            let before = o;
            let current = match o.shadows {
                ShadowOverride::Scene => "as the scene says".to_string(),
                ShadowOverride::Off => "off".to_string(),
                ShadowOverride::Technique(t) => techniques()
                    .iter()
                    .find(|(_, f)| match f {
                        Some(f) => *f == t.filter && t.warp == ermes::ShadowWarp::Uniform,
                        None => t.warp == ermes::ShadowWarp::Lispsm,
                    })
                    .map_or("custom".into(), |(n, _)| n.to_string()),
            };
            let base = match o.shadows {
                ShadowOverride::Technique(t) => t,
                _ => {
                    let d = ermes::ShadowerDesc::new(ermes::NodeId::ROOT);
                    ShadowTechnique {
                        map_size: d.map_size,
                        filter: d.filter,
                        bias: d.bias,
                        warp: ermes::ShadowWarp::Uniform,
                    }
                }
            };
            egui::ComboBox::from_label("shadows")
                .selected_text(current)
                .show_ui(ui, |ui| {
                    if ui.selectable_label(false, "as the scene says").clicked() {
                        o.shadows = ShadowOverride::Scene;
                    }
                    if ui.selectable_label(false, "off").clicked() {
                        o.shadows = ShadowOverride::Off;
                    }
                    for (name, filter) in techniques() {
                        if ui.selectable_label(false, name).clicked() {
                            o.shadows = ShadowOverride::Technique(match filter {
                                Some(f) => ShadowTechnique {
                                    filter: f,
                                    warp: ermes::ShadowWarp::Uniform,
                                    ..base
                                },
                                None => ShadowTechnique {
                                    filter: ermes::ShadowFilter::Pcf { radius: 1 },
                                    warp: ermes::ShadowWarp::Lispsm,
                                    ..base
                                },
                            });
                        }
                    }
                });
            if let ShadowOverride::Technique(mut t) = o.shadows {
                let mut log2 = (t.map_size as f32).log2().round() as u32;
                ui.add(egui::Slider::new(&mut log2, 8..=12).text("map size (log2)"));
                t.map_size = 1 << log2;
                ui.add(egui::Slider::new(&mut t.bias.depth, 0.0..=0.2).text("depth bias (m)"));
                ui.add(egui::Slider::new(&mut t.bias.slope, 0.0..=4.0).text("slope bias (texels)"));
                ui.add(
                    egui::Slider::new(&mut t.bias.normal, 0.0..=4.0).text("normal offset (texels)"),
                );
                o.shadows = ShadowOverride::Technique(t);
            }
            let mut fog = !o.no_fog;
            ui.checkbox(&mut fog, "fog");
            o.no_fog = !fog;
            debug_views(ui, v.has_wireframe, &mut o.debug);
            if o != before {
                actions.overrides = Some(o);
            }
        });
}

/// The debug views: wireframe, bounding spheres, and the shadow map or mask inset.
fn debug_views(ui: &mut egui::Ui, has_wireframe: bool, d: &mut specus::DebugViews) {
    use specus::DebugInset;
    ui.separator();
    ui.label("debug views");
    ui.add_enabled(
        has_wireframe,
        egui::Checkbox::new(&mut d.wireframe, "wireframe"),
    )
    .on_disabled_hover_text("this GPU cannot rasterise polygons as lines");
    ui.checkbox(&mut d.bounds, "bounding spheres (what culling kept)");
    ui.horizontal(|ui| {
        ui.label("inset");
        ui.radio_value(&mut d.inset, DebugInset::None, "none");
        ui.radio_value(&mut d.inset, DebugInset::ShadowMap, "shadow map");
        ui.radio_value(&mut d.inset, DebugInset::ShadowMask, "shadow mask")
            .on_hover_text("gradient shadowers only: the others have no mask");
    });
}

fn performance(ui: &mut egui::Ui, v: &PanelView<'_>) {
    egui::CollapsingHeader::new("Performance")
        .default_open(true)
        .show(ui, |ui| {
            let last = v.frame_ms.last().copied().unwrap_or(0.0);
            let overruns = v.frame_ms.iter().filter(|&&m| m > PERIOD_MS).count();
            ui.label(format!("frame {last:.1} ms"));
            ui.label(format!(
                "state creation {:.1} ms, rendering {:.1} ms",
                v.tick_ms, v.render_ms
            ));
            ui.label(format!(
                "overruns of the {PERIOD_MS:.0} ms period: {overruns} of the last {}",
                v.frame_ms.len()
            ));
            let (budget, spent) = v.budget;
            let names = [
                "triangles",
                "texture bytes",
                "instructions",
                "audio channels",
            ];
            egui::Grid::new("budget").striped(true).show(ui, |ui| {
                ui.label("budget");
                ui.label("spent");
                ui.label("of");
                ui.end_row();
                for k in 0..4 {
                    ui.label(names[k]);
                    ui.label(spent[k].to_string());
                    ui.label(budget[k].to_string());
                    ui.end_row();
                }
            });
            let s = &v.stats;
            ui.label(format!(
                "{} cellulae; {} triangles in {} draw calls",
                v.cellulae, s.triangles, s.draws
            ));
            ui.label(format!(
                "objects {} visible, {} culled; {} shadow maps ({} casters)",
                s.visible_objects, s.culled_objects, s.shadow_maps, s.shadow_casters
            ));
            if s.sh_vertices > 0 {
                ui.add(
                    egui::ProgressBar::new(s.sh_progress())
                        .text(format!("SH lighting: {} vertices", s.sh_vertices))
                        .show_percentage(),
                );
            }
            ui.label(format!("GPU: {}", v.memory));
            let points: Vec<[f64; 2]> = v
                .frame_ms
                .iter()
                .enumerate()
                .map(|(i, &m)| [i as f64, f64::from(m)])
                .collect();
            egui_plot::Plot::new("frame times")
                .height(110.0)
                .include_y(0.0)
                .include_y(f64::from(PERIOD_MS) * 1.5)
                .include_x(HISTORY as f64)
                .allow_drag(false)
                .allow_zoom(false)
                .allow_scroll(false)
                .y_axis_label("ms")
                .show(ui, |plot| {
                    plot.line(egui_plot::Line::new("frame", points));
                    plot.hline(
                        egui_plot::HLine::new("period", f64::from(PERIOD_MS))
                            .color(egui::Color32::DARK_RED),
                    );
                });
        });
}

fn inspector(ui: &mut egui::Ui, v: &PanelView<'_>, actions: &mut Actions) {
    let Some(inspected) = v.inspected else {
        return;
    };
    egui::CollapsingHeader::new("Tabula")
        .default_open(true)
        .show(ui, |ui| match inspected {
            Err(nothing) => {
                ui.label(nothing);
            }
            Ok(d) => {
                ui.strong(format!("{}/{}", d.legion, d.name));
                ui.label(format!(
                    "serial {:#018x}, version {}",
                    d.serial,
                    d.version
                        .map_or("(from a folder)".into(), |v| v.to_string())
                ));
                ui.label(format!(
                    "instance {}, cellula {}{}",
                    d.tabula.0,
                    d.cellula,
                    d.parent
                        .map_or(String::new(), |p| format!(", instanced by {}", p.0))
                ));
                if !d.params.is_empty() {
                    egui::Grid::new("params").striped(true).show(ui, |ui| {
                        for p in &d.params {
                            ui.label(&p.name).on_hover_text(&p.description);
                            ui.label(p.value.to_string());
                            ui.end_row();
                        }
                    });
                }
                if !d.description.is_empty() {
                    ui.label(egui::RichText::new(&d.description).small());
                }
            }
        });
    if ui.button("Close").clicked() {
        actions.close_inspector = true;
    }
}

/// A distance (or speed) with a unit that suits its size.
pub fn metres(m: f64) -> String {
    let a = m.abs();
    if a >= 1.0e9 {
        format!("{:.3e} m", m)
    } else if a >= 1.0e3 {
        format!("{:.2} km", m / 1.0e3)
    } else if a >= 1.0 {
        format!("{m:.2} m")
    } else if a >= 1.0e-2 {
        format!("{:.1} cm", m * 1.0e2)
    } else {
        format!("{:.2} mm", m * 1.0e3)
    }
}
