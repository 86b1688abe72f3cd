//! The thesis's leg views, redrawn with plotters (what its MATLAB functions `DibujarInicial`,
//! `DibujarMov`, `Dibujar3d`, `Representar` and `DibujarRobot` drew): a 3-D view of the leg
//! beside its projections on the X-Z and Y-Z planes, links and joints drawn, the axes of the
//! joints that move drawn as lines, the initial state in blue and yellow and the final state
//! in red and green; plus the walk as an animation, the fix-point converging, and the
//! fix-point's error against iteration.
//!
//! Every figure is written as PNG and SVG (animations as GIF). The projections have equal
//! scale on both axes, in cm. This module only draws: what it draws is computed by
//! [`crate::scenes`].

use crate::ik_comparison::Trial;
pub use crate::scenes::{BipedFrame, Frame, LegScene, Scenes, Series};
use crate::ExperimentError;
use plotters::coord::Shift;
use plotters::prelude::*;
use screwkin::backend::Nalgebra;
use screwkin::chain::ChainState;
use std::path::{Path, PathBuf};

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

/// The initial state's links (blue) and joints (yellow, outlined so that they read on white).
const INITIAL_LINK: RGBColor = RGBColor(30, 80, 220);
const INITIAL_JOINT: RGBColor = RGBColor(240, 200, 0);
/// The final state's links (red) and joints (green).
const FINAL_LINK: RGBColor = RGBColor(210, 30, 30);
const FINAL_JOINT: RGBColor = RGBColor(20, 160, 60);
const AXIS_LINE: RGBColor = RGBColor(90, 90, 90);
const FONT: &str = "sans-serif";

/// The size of a leg figure in pixels.
pub const LEG_FIGURE_SIZE: (u32, u32) = (1650, 620);
/// The size of an animation frame and of the convergence plot.
pub const FRAME_SIZE: (u32, u32) = (900, 620);

fn draw_error<E: std::error::Error + Send + Sync + 'static>(
    e: DrawingAreaErrorKind<E>,
) -> ExperimentError {
    ExperimentError::Figure(format!("drawing failed: {e}"))
}

/// The points a leg is drawn through: the waist centre, the five axis points, the foot.
fn leg_points(state: &ChainState<B>) -> Vec<V> {
    let mut p = vec![V::zeros()];
    p.extend(state.axis_points.iter().copied());
    p.push(*state.end_effector.translation());
    p
}

/// The sole: a footprint along the foot's own x (lateral) and y (forward) axes.
fn sole(state: &ChainState<B>) -> Vec<V> {
    let g = &state.end_effector;
    let r = g.rotation().matrix();
    let (x, y) = (r.column(0).into_owned(), r.column(1).into_owned());
    let c = *g.translation();
    vec![
        c - y * 1.5 - x * 1.0,
        c + y * 3.0 - x * 1.0,
        c + y * 3.0 + x * 1.0,
        c - y * 1.5 + x * 1.0,
        c - y * 1.5 - x * 1.0,
    ]
}

/// Bounds of a set of points in two coordinates, widened to equal spans matching the pixel
/// aspect `w / h` of the plotting area, with a margin.
fn equal_scale_ranges(pts: &[(f64, f64)], w: f64, h: f64) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    let margin = 2.0;
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let (mut sx, mut sy) = (x1 - x0 + 2.0 * margin, y1 - y0 + 2.0 * margin);
    // Equal scale: units per pixel the same on both axes.
    let per_px = (sx / w).max(sy / h);
    sx = per_px * w;
    sy = per_px * h;
    (
        (cx - sx / 2.0, cx + sx / 2.0),
        (cy - sy / 2.0, cy + sy / 2.0),
    )
}

type Projection = fn(&V) -> (f64, f64);

fn draw_projection<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    scene: &LegScene,
    caption: &str,
    labels: (&str, &str),
    project: Projection,
    trace: &[V],
    target: Option<V>,
) -> Result<(), ExperimentError>
where
    DB::ErrorType: 'static,
{
    let mut all: Vec<(f64, f64)> = trace.iter().chain(target.iter()).map(project).collect();
    for s in [&scene.before, &scene.after] {
        all.extend(leg_points(s).iter().map(project));
        all.extend(sole(s).iter().map(project));
    }
    // Measure the plotting area once, then build the chart with equal-scale ranges.
    let build = |xr: (f64, f64), yr: (f64, f64)| {
        ChartBuilder::on(area)
            .caption(caption, (FONT, 22))
            .margin(14)
            .x_label_area_size(42)
            .y_label_area_size(56)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
    };
    let probe = build((0.0, 1.0), (0.0, 1.0)).map_err(draw_error)?;
    let (w, h) = probe.plotting_area().dim_in_pixel();
    drop(probe);
    area.fill(&WHITE).map_err(draw_error)?;
    let (xr, yr) = equal_scale_ranges(&all, w as f64, h as f64);
    let mut chart = build(xr, yr).map_err(draw_error)?;
    chart
        .configure_mesh()
        .x_desc(labels.0)
        .y_desc(labels.1)
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(draw_error)?;
    if trace.len() > 1 {
        let path: Vec<(f64, f64)> = trace.iter().map(project).collect();
        chart
            .draw_series(std::iter::once(PathElement::new(
                path,
                RGBColor(150, 60, 170).stroke_width(2),
            )))
            .map_err(draw_error)?;
    }
    if let Some(t) = target {
        let at = project(&t);
        chart
            .draw_series(std::iter::once(Cross::new(at, 9, BLACK.stroke_width(2))))
            .map_err(draw_error)?;
        chart
            .draw_series(std::iter::once(Text::new(
                "target",
                (at.0 + 0.6, at.1 - 0.6),
                (FONT, 16),
            )))
            .map_err(draw_error)?;
    }
    for (state, axes, link, joint, width) in [
        (
            &scene.before,
            &scene.axes_before,
            INITIAL_LINK,
            INITIAL_JOINT,
            3u32,
        ),
        (
            &scene.after,
            &scene.axes_after,
            FINAL_LINK,
            FINAL_JOINT,
            3u32,
        ),
    ] {
        for &j in &scene.moving {
            let (r, w) = (state.axis_points[j], axes[j]);
            let line = [project(&(r - w * 4.0)), project(&(r + w * 4.0))];
            chart
                .draw_series(std::iter::once(PathElement::new(
                    line.to_vec(),
                    AXIS_LINE.stroke_width(1),
                )))
                .map_err(draw_error)?;
        }
        let pts: Vec<(f64, f64)> = leg_points(state).iter().map(project).collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), link.stroke_width(width)))
            .map_err(draw_error)?;
        chart
            .draw_series(
                PathElement::new(
                    sole(state).iter().map(project).collect::<Vec<_>>(),
                    link.stroke_width(2),
                )
                .into_iter_once(),
            )
            .map_err(draw_error)?;
        chart
            .draw_series(pts[1..6].iter().map(|&p| Circle::new(p, 6, joint.filled())))
            .map_err(draw_error)?;
        chart
            .draw_series(
                pts[1..6]
                    .iter()
                    .map(|&p| Circle::new(p, 6, BLACK.stroke_width(1))),
            )
            .map_err(draw_error)?;
    }
    Ok(())
}

trait IntoIterOnce: Sized {
    fn into_iter_once(self) -> std::iter::Once<Self> {
        std::iter::once(self)
    }
}
impl<T> IntoIterOnce for T {}

fn draw_3d<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    scene: &LegScene,
) -> Result<(), ExperimentError>
where
    DB::ErrorType: 'static,
{
    let mut all: Vec<V> = Vec::new();
    for s in [&scene.before, &scene.after] {
        all.extend(leg_points(s));
    }
    let lo = |f: fn(&V) -> f64| all.iter().map(f).fold(f64::MAX, f64::min) - 2.0;
    let hi = |f: fn(&V) -> f64| all.iter().map(f).fold(f64::MIN, f64::max) + 2.0;
    // One cube for all three axes (equal scale), centred on the points.
    let span = [
        hi(|p| p.x) - lo(|p| p.x),
        hi(|p| p.y) - lo(|p| p.y),
        hi(|p| p.z) - lo(|p| p.z),
    ]
    .into_iter()
    .fold(0.0, f64::max);
    let centre = |f: fn(&V) -> f64| (lo(f) + hi(f)) / 2.0;
    let r = |c: f64| (c - span / 2.0)..(c + span / 2.0);
    let (cx, cy, cz) = (centre(|p| p.x), centre(|p| p.y), centre(|p| p.z));
    // plotters' 3-D y axis is vertical: plot (x, z, y) so that the robot's z is up.
    let mut chart = ChartBuilder::on(area)
        .caption("3-D view (cm): x right, y left, z up", (FONT, 22))
        .margin(14)
        .build_cartesian_3d(r(cx), r(cz), r(cy))
        .map_err(draw_error)?;
    chart.with_projection(|mut pb| {
        pb.yaw = -0.75;
        pb.pitch = 0.35;
        pb.scale = 0.85;
        pb.into_matrix()
    });
    chart
        .configure_axes()
        .label_style((FONT, 13))
        .draw()
        .map_err(draw_error)?;
    let to3 = |p: &V| (p.x, p.z, p.y);
    let entries = [
        (
            &scene.before,
            &scene.axes_before,
            INITIAL_LINK,
            INITIAL_JOINT,
            "initial",
        ),
        (
            &scene.after,
            &scene.axes_after,
            FINAL_LINK,
            FINAL_JOINT,
            "final",
        ),
    ];
    for (state, axes, link, joint, name) in entries {
        for &j in &scene.moving {
            let (p, w) = (state.axis_points[j], axes[j]);
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![to3(&(p - w * 4.0)), to3(&(p + w * 4.0))],
                    AXIS_LINE.stroke_width(1),
                )))
                .map_err(draw_error)?;
        }
        let pts: Vec<(f64, f64, f64)> = leg_points(state).iter().map(to3).collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), link.stroke_width(3)))
            .map_err(draw_error)?
            .label(format!("{name} links"))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], link.stroke_width(3))
            });
        chart
            .draw_series(pts[1..6].iter().map(|&p| Circle::new(p, 6, joint.filled())))
            .map_err(draw_error)?
            .label(format!("{name} joints"))
            .legend(move |(x, y)| Circle::new((x + 11, y), 6, joint.filled()));
        chart
            .draw_series(
                pts[1..6]
                    .iter()
                    .map(|&p| Circle::new(p, 6, BLACK.stroke_width(1))),
            )
            .map_err(draw_error)?;
    }
    if !scene.moving.is_empty() {
        chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64, f64)>>())
            .map_err(draw_error)?
            .label("axes of the moving joints")
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], AXIS_LINE.stroke_width(1))
            });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .label_font((FONT, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(draw_error)?;
    Ok(())
}

/// Draws a leg figure on any plotters backend.
pub fn draw_leg<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    scene: &LegScene,
) -> Result<(), ExperimentError>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(draw_error)?;
    let (title, body) = root.split_vertically(56);
    title
        .draw_text(
            &scene.title,
            &(FONT, 26).into_font().color(&BLACK),
            (20, 14),
        )
        .map_err(draw_error)?;
    let (w, _) = body.dim_in_pixel();
    let (left, rest) = body.split_horizontally(w * 36 / 100);
    let (mid, right) = rest.split_horizontally(w * 32 / 100);
    draw_3d(&left, scene)?;
    draw_projection(
        &mid,
        scene,
        "projection on X-Z (front view)",
        ("x (cm)", "z (cm)"),
        |p| (p.x, p.z),
        &[],
        scene.target,
    )?;
    draw_projection(
        &right,
        scene,
        "projection on Y-Z (side view)",
        ("y (cm)", "z (cm)"),
        |p| (p.y, p.z),
        &[],
        scene.target,
    )?;
    root.present().map_err(draw_error)?;
    Ok(())
}

/// Writes a leg figure as `<stem>.png` and `<stem>.svg`; returns the two paths.
pub fn write_leg_figure(stem: &Path, scene: &LegScene) -> Result<Vec<PathBuf>, ExperimentError> {
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    draw_leg(
        BitMapBackend::new(&png, LEG_FIGURE_SIZE).into_drawing_area(),
        scene,
    )?;
    draw_leg(
        SVGBackend::new(&svg, LEG_FIGURE_SIZE).into_drawing_area(),
        scene,
    )?;
    Ok(vec![png, svg])
}

/// Writes one leg figure to `path` (PNG or SVG by its extension).
pub fn write_leg_figure_to(path: &Path, scene: &LegScene) -> Result<(), ExperimentError> {
    match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => draw_leg(
            SVGBackend::new(path, LEG_FIGURE_SIZE).into_drawing_area(),
            scene,
        ),
        Some("png") => draw_leg(
            BitMapBackend::new(path, LEG_FIGURE_SIZE).into_drawing_area(),
            scene,
        ),
        _ => Err(ExperimentError::Figure(format!(
            "{}: the file name must end in .png or .svg",
            path.display()
        ))),
    }
}

fn draw_frame<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    frame: &Frame,
    project_yz: bool,
) -> Result<(), ExperimentError>
where
    DB::ErrorType: 'static,
{
    let scene = &frame.scene;
    root.fill(&WHITE).map_err(draw_error)?;
    let (title_area, body) = root.split_vertically(50);
    title_area
        .draw_text(
            &scene.title,
            &(FONT, 22).into_font().color(&BLACK),
            (16, 12),
        )
        .map_err(draw_error)?;
    let (caption, project): (&str, Projection) = if project_yz {
        ("Y-Z (side view)", |p| (p.y, p.z))
    } else {
        ("X-Z (front view)", |p| (p.x, p.z))
    };
    let labels = (if project_yz { "y (cm)" } else { "x (cm)" }, "z (cm)");
    draw_projection(
        &body,
        scene,
        caption,
        labels,
        project,
        &frame.trace,
        scene.target,
    )?;
    root.present().map_err(draw_error)?;
    Ok(())
}

/// Writes animation frames as a GIF (side view), `delay_ms` per frame; returns the number
/// of frames.
pub fn write_gif(path: &Path, frames: &[Frame], delay_ms: u32) -> Result<usize, ExperimentError> {
    let root = BitMapBackend::gif(path, FRAME_SIZE, delay_ms)
        .map_err(|e| ExperimentError::Figure(format!("gif: {e}")))?
        .into_drawing_area();
    for frame in frames {
        draw_frame(root.clone(), frame, true)?;
    }
    Ok(frames.len())
}

/// The right leg's colour in the two-legged walk, and the left's.
const RIGHT_LEG: RGBColor = RGBColor(210, 30, 30);
const LEFT_LEG: RGBColor = RGBColor(30, 80, 220);

/// Draws one frame of the two-legged walk: the front view (X-Z) and the side view (Y-Z),
/// with fixed ranges `ranges` (x, y, z in cm) for the whole animation, the ground at z = 0.
pub fn draw_biped_frame<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    frame: &BipedFrame,
    ranges: [(f64, f64); 3],
) -> Result<(), ExperimentError>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(draw_error)?;
    let (title, body) = root.split_vertically(50);
    title
        .draw_text(
            &frame.title,
            &(FONT, 22).into_font().color(&BLACK),
            (16, 12),
        )
        .map_err(draw_error)?;
    let (w, _) = body.dim_in_pixel();
    let (front, side) = body.split_horizontally(w * 35 / 100);
    let views: [(&DrawingArea<DB, Shift>, &str, &str, usize); 2] = [
        (&front, "front view (X-Z)", "x (cm)", 0),
        (&side, "side view (Y-Z)", "y (cm)", 1),
    ];
    for (area, caption, label, axis) in views {
        let (h0, h1) = ranges[axis];
        let (z0, z1) = ranges[2];
        let mut chart = ChartBuilder::on(area)
            .caption(caption, (FONT, 18))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(44)
            .build_cartesian_2d(h0..h1, z0..z1)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc(label)
            .y_desc("z (cm)")
            .label_style((FONT, 14))
            .draw()
            .map_err(draw_error)?;
        let flat = |p: &V| (p[axis], p.z);
        chart
            .draw_series(LineSeries::new(
                vec![(h0, 0.0), (h1, 0.0)],
                BLACK.stroke_width(2),
            ))
            .map_err(draw_error)?;
        for (points, trace, colour, name) in [
            (&frame.right, &frame.right_trace, RIGHT_LEG, "right leg"),
            (&frame.left, &frame.left_trace, LEFT_LEG, "left leg"),
        ] {
            chart
                .draw_series(LineSeries::new(
                    trace.iter().map(flat),
                    colour.mix(0.4).stroke_width(1),
                ))
                .map_err(draw_error)?;
            chart
                .draw_series(LineSeries::new(
                    points.iter().map(flat),
                    colour.stroke_width(3),
                ))
                .map_err(draw_error)?
                .label(name)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(3))
                });
            chart
                .draw_series(
                    points[1..]
                        .iter()
                        .map(|p| Circle::new(flat(p), 4, colour.filled())),
                )
                .map_err(draw_error)?;
        }
        // The pelvis: the two legs' waist-to-hip segments meet at the waist centre.
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FONT, 14))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(draw_error)?;
    }
    root.present().map_err(draw_error)?;
    Ok(())
}

/// The ranges (x, y, z, cm) that hold every point of the walk, with a margin; x and z
/// symmetric enough to read.
fn biped_ranges(frames: &[BipedFrame]) -> [(f64, f64); 3] {
    let mut r = [(f64::MAX, f64::MIN); 3];
    for p in frames.iter().flat_map(|f| f.right.iter().chain(&f.left)) {
        for (i, range) in r.iter_mut().enumerate() {
            range.0 = range.0.min(p[i]);
            range.1 = range.1.max(p[i]);
        }
    }
    let m = 2.0;
    [
        (r[0].0 - m, r[0].1 + m),
        (r[1].0 - m, r[1].1 + m),
        (r[2].0.min(0.0) - m, r[2].1 + m),
    ]
}

/// Writes the two-legged walk as a GIF, `delay_ms` per frame; returns the number of frames.
pub fn write_biped_gif(
    path: &Path,
    frames: &[BipedFrame],
    delay_ms: u32,
) -> Result<usize, ExperimentError> {
    let ranges = biped_ranges(frames);
    let root = BitMapBackend::gif(path, (1200, 560), delay_ms)
        .map_err(|e| ExperimentError::Figure(format!("gif: {e}")))?
        .into_drawing_area();
    for frame in frames {
        draw_biped_frame(root.clone(), frame, ranges)?;
    }
    Ok(frames.len())
}

/// The fix-point's position error against iteration (log scale) on each thesis target.
pub fn draw_convergence<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    series: &[Series],
) -> Result<(), ExperimentError>
where
    DB::ErrorType: 'static,
{
    const COLOURS: [RGBColor; 3] = [
        RGBColor(210, 30, 30),
        RGBColor(30, 80, 220),
        RGBColor(20, 160, 60),
    ];
    let n = series.iter().map(|s| s.errors.len()).max().unwrap_or(1);
    root.fill(&WHITE).map_err(draw_error)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "The recursive fix-point: position error against iteration",
            (FONT, 24),
        )
        .margin(16)
        .x_label_area_size(46)
        .y_label_area_size(76)
        .build_cartesian_2d(0.5f64..(n as f64 + 0.5), (1e-15f64..10.0).log_scale())
        .map_err(draw_error)?;
    chart
        .configure_mesh()
        .x_desc("iteration (pass)")
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_desc("position error (cm)")
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .draw()
        .map_err(draw_error)?;
    for (i, s) in series.iter().enumerate() {
        let color = COLOURS[i % COLOURS.len()];
        let pts: Vec<(f64, f64)> = s
            .errors
            .iter()
            .enumerate()
            .map(|(i, e)| ((i + 1) as f64, e.max(1e-15)))
            .collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
            .map_err(draw_error)?
            .label(&s.name)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], color.stroke_width(2))
            });
        chart
            .draw_series(pts.iter().map(|&p| Circle::new(p, 4, color.filled())))
            .map_err(draw_error)?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 16))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .map_err(draw_error)?;
    root.present().map_err(draw_error)?;
    Ok(())
}

/// Every figure of `screwkin reproduce` from its computed scenes, written to `dir`; returns
/// the files written.
pub fn write_all(dir: &Path, scenes: &Scenes) -> Result<Vec<PathBuf>, ExperimentError> {
    std::fs::create_dir_all(dir).map_err(|source| ExperimentError::Io {
        path: dir.display().to_string(),
        source,
    })?;
    let mut files = Vec::new();
    for (stem, scene) in &scenes.legs {
        files.extend(write_leg_figure(&dir.join(stem), scene)?);
    }
    let walk = dir.join("walk.gif");
    write_gif(&walk, &scenes.walk, 80)?;
    files.push(walk);
    let biped = dir.join("biped_walk.gif");
    write_biped_gif(&biped, &scenes.biped, 50)?;
    files.push(biped);
    let fix = dir.join("fixpoint_4_2_4_target.gif");
    write_gif(&fix, &scenes.fixpoint, 400)?;
    files.push(fix);
    for ext in ["png", "svg"] {
        let path = dir.join(format!("convergence.{ext}"));
        if ext == "png" {
            draw_convergence(
                BitMapBackend::new(&path, FRAME_SIZE).into_drawing_area(),
                &scenes.convergence,
            )?;
        } else {
            draw_convergence(
                SVGBackend::new(&path, FRAME_SIZE).into_drawing_area(),
                &scenes.convergence,
            )?;
        }
        files.push(path);
    }
    Ok(files)
}

/// What a workspace figure colours each target by.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WorkspaceMeasure {
    /// log10 of the position error (cm).
    Error,
    /// The iterations used.
    Iterations,
}

/// The sagittal workspace of one IK method: each grid target (y, z) a cell coloured by its
/// error (log scale) or its iterations.
pub fn draw_workspace<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    method: &str,
    trials: &[Trial],
    step: f64,
    measure: WorkspaceMeasure,
) -> Result<(), ExperimentError>
where
    DB::ErrorType: 'static,
{
    let cells: Vec<&Trial> = trials.iter().filter(|t| t.method == method).collect();
    let value = |t: &Trial| match measure {
        WorkspaceMeasure::Error => t.position_error.max(1e-16).log10(),
        WorkspaceMeasure::Iterations => t.iterations as f64,
    };
    let (lo, hi) = match measure {
        WorkspaceMeasure::Error => (-16.0, 1.5),
        WorkspaceMeasure::Iterations => (
            1.0,
            cells
                .iter()
                .map(|t| t.iterations as f64)
                .fold(1.0, f64::max),
        ),
    };
    root.fill(&WHITE).map_err(draw_error)?;
    let (main, bar) = root.split_horizontally(FRAME_SIZE.0 - 130);
    let what = match measure {
        WorkspaceMeasure::Error => "position error (log10 cm)",
        WorkspaceMeasure::Iterations => "iterations",
    };
    let mut chart = ChartBuilder::on(&main)
        .caption(
            format!("{method}: {what} over the sagittal plane (x = 2.5 cm)"),
            (FONT, 22),
        )
        .margin(14)
        .x_label_area_size(42)
        .y_label_area_size(56)
        .build_cartesian_2d(-16.5f64..16.5, -26.5f64..2.5)
        .map_err(draw_error)?;
    chart
        .configure_mesh()
        .x_desc("y (cm)")
        .y_desc("z (cm)")
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .disable_mesh()
        .draw()
        .map_err(draw_error)?;
    let colour = |v: f64| {
        let t = ((v - lo) / (hi - lo).max(1e-12)).clamp(0.0, 1.0);
        ViridisRGB::get_color(t)
    };
    let h = step / 2.0;
    chart
        .draw_series(cells.iter().map(|t| {
            let (y, z) = t.target;
            Rectangle::new([(y - h, z - h), (y + h, z + h)], colour(value(t)).filled())
        }))
        .map_err(draw_error)?;
    // The hip-pitch axis, for orientation.
    chart
        .draw_series(std::iter::once(Cross::new(
            (0.0, -4.0),
            8,
            WHITE.stroke_width(2),
        )))
        .map_err(draw_error)?;
    // The colour bar.
    let mut cb = ChartBuilder::on(&bar)
        .margin_top(60)
        .margin_bottom(56)
        .margin_right(20)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0f64..1.0, lo..hi)
        .map_err(draw_error)?;
    cb.configure_mesh()
        .disable_x_axis()
        .disable_mesh()
        .label_style((FONT, 14))
        .draw()
        .map_err(draw_error)?;
    let n = 100;
    cb.draw_series((0..n).map(|i| {
        let a = lo + (hi - lo) * i as f64 / n as f64;
        let b = lo + (hi - lo) * (i + 1) as f64 / n as f64;
        Rectangle::new([(0.0, a), (1.0, b)], colour((a + b) / 2.0).filled())
    }))
    .map_err(draw_error)?;
    root.present().map_err(draw_error)?;
    Ok(())
}

/// The workspace figures of every method (PNG), by error and by iterations.
pub fn write_workspace_figures(
    dir: &Path,
    trials: &[Trial],
    step: f64,
) -> Result<Vec<PathBuf>, ExperimentError> {
    std::fs::create_dir_all(dir).map_err(|source| ExperimentError::Io {
        path: dir.display().to_string(),
        source,
    })?;
    let mut out = Vec::new();
    for m in crate::ik_comparison::methods() {
        for (measure, name) in [
            (WorkspaceMeasure::Error, "error"),
            (WorkspaceMeasure::Iterations, "iterations"),
        ] {
            let path = dir.join(format!("workspace_{m}_{name}.png"));
            draw_workspace(
                BitMapBackend::new(&path, FRAME_SIZE).into_drawing_area(),
                m,
                trials,
                step,
                measure,
            )?;
            out.push(path);
        }
    }
    Ok(out)
}

/// The real-robot comparison: solve rate against mean time per solve (log scale), one
/// panel per robot, our general methods, our closed form and TRAC-IK's solve types as
/// labelled points.
pub fn draw_real_robots<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    reports: &[crate::real_robots::RobotReport],
) -> Result<(), ExperimentError>
where
    DB::ErrorType: 'static,
{
    use crate::real_robots::Side;
    root.fill(&WHITE).map_err(draw_error)?;
    let columns = 3usize;
    let rows = reports.len().div_ceil(columns).max(1);
    let panels = root.split_evenly((rows, columns));
    for (panel, r) in panels.into_iter().zip(reports) {
        let times: Vec<f64> = r.rows.iter().map(|(_, m)| m.mean_us.max(0.1)).collect();
        let lo = times.iter().copied().fold(f64::INFINITY, f64::min) / 2.0;
        let hi = times.iter().copied().fold(0.0, f64::max) * 8.0;
        let floor = r
            .rows
            .iter()
            .map(|(_, m)| 100.0 * m.solve_rate)
            .fold(100.0f64, f64::min);
        let bottom = (floor - 5.0).clamp(0.0, 95.0).floor();
        let mut chart = ChartBuilder::on(&panel)
            .caption(
                format!("{} ({} joints)", r.robot.name, r.joints),
                (FONT, 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d((lo..hi).log_scale(), bottom..101.0)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc("mean time per solve (us)")
            .y_desc("solve rate (%)")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .label_style((FONT, 12))
            .axis_desc_style((FONT, 13))
            .draw()
            .map_err(draw_error)?;
        for (side, m) in &r.rows {
            let color = match side {
                Side::General => INITIAL_LINK,
                Side::Closed => FINAL_JOINT,
                Side::Peer => FINAL_LINK,
            };
            let p = (m.mean_us.max(0.1), 100.0 * m.solve_rate);
            let font = (FONT, 12).into_font().color(&color);
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at(p)
                        + Circle::new((0, 0), 5, color.filled())
                        + Text::new(m.method.clone(), (8, -5), font),
                ))
                .map_err(draw_error)?;
        }
    }
    root.present().map_err(draw_error)?;
    Ok(())
}

/// [`draw_real_robots`] to the SVG file `path` (committed beside the report, which only
/// `experiments/ik_real_robots.sh` regenerates).
pub fn write_real_robots(
    path: &Path,
    reports: &[crate::real_robots::RobotReport],
) -> Result<(), ExperimentError> {
    let rows = reports.len().div_ceil(3).max(1) as u32;
    draw_real_robots(
        SVGBackend::new(path, (1500, 420 * rows)).into_drawing_area(),
        reports,
    )
}
