//! Line charts in SVG and PNG, drawn in pure Rust (plotters with a bundled DejaVu Sans font:
//! no fontconfig, no freetype).

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::Error;

/// One curve: its legend and its points.
pub struct Curve {
    /// Legend text.
    pub label: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
}

/// A chart: title, axis labels with units, curves.
pub struct Chart {
    /// Title.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// The curves.
    pub curves: Vec<Curve>,
}

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("../assets/DejaVuSans.ttf");
        // A bundled, known-good font: failure here is a broken checkout.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, bytes);
    });
}

const COLOURS: [RGBColor; 6] = [
    RGBColor(0, 90, 181),
    RGBColor(220, 50, 32),
    RGBColor(0, 150, 80),
    RGBColor(150, 60, 170),
    RGBColor(230, 140, 0),
    RGBColor(90, 90, 90),
];

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        lo.abs().max(1e-12) * 0.1
    };
    (lo - pad, hi + pad)
}

/// A tick label: plain decimals in the everyday range, scientific notation outside it.
fn tick(v: &f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-3..1e5).contains(&a) {
        let s = format!("{v:.5}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.2e}")
    }
}

/// The upper or lower corner, left or right, that the curves cross least.
fn legend_corner(chart: &Chart, (x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> SeriesLabelPosition {
    let corners = [
        (SeriesLabelPosition::UpperRight, 0.6, 1.0, 0.7, 1.0),
        (SeriesLabelPosition::UpperLeft, 0.0, 0.4, 0.7, 1.0),
        (SeriesLabelPosition::LowerRight, 0.6, 1.0, 0.0, 0.3),
        (SeriesLabelPosition::LowerLeft, 0.0, 0.4, 0.0, 0.3),
    ];
    let crowd = |(fx0, fx1, fy0, fy1): (f64, f64, f64, f64)| {
        chart
            .curves
            .iter()
            .flat_map(|c| &c.points)
            .filter(|(x, y)| {
                let (fx, fy) = ((x - x0) / (x1 - x0), (y - y0) / (y1 - y0));
                (fx0..=fx1).contains(&fx) && (fy0..=fy1).contains(&fy)
            })
            .count()
    };
    corners
        .into_iter()
        .min_by_key(|&(_, a, b, c, d)| crowd((a, b, c, d)))
        .map(|c| c.0)
        .unwrap_or(SeriesLabelPosition::UpperRight)
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, chart: &Chart) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (x0, x1) = range(
        chart
            .curves
            .iter()
            .flat_map(|c| c.points.iter().map(|p| p.0)),
    );
    let (y0, y1) = range(
        chart
            .curves
            .iter()
            .flat_map(|c| c.points.iter().map(|p| p.1)),
    );
    let mut ctx = ChartBuilder::on(&root)
        .caption(&chart.title, ("sans-serif", 22))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(84)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(&e))?;
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .y_label_formatter(&tick)
        .draw()
        .map_err(|e| err(&e))?;
    for (i, curve) in chart.curves.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        ctx.draw_series(LineSeries::new(
            curve.points.iter().copied(),
            colour.stroke_width(2),
        ))
        .map_err(|e| err(&e))?
        .label(curve.label.clone())
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(2)));
    }
    ctx.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .position(legend_corner(chart, (x0, x1), (y0, y1)))
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}

/// Draw a chart to `STEM.svg` and `STEM.png`.
pub fn save(stem: &Path, chart: &Chart) -> Result<(), Error> {
    register_font();
    if let Some(dir) = stem.parent() {
        std::fs::create_dir_all(dir).map_err(|e| Error::File {
            path: dir.display().to_string(),
            reason: e.to_string(),
        })?;
    }
    let size = (960, 600);
    let svg = stem.with_extension("svg");
    let png = stem.with_extension("png");
    let fail = |path: &Path, reason: String| Error::File {
        path: path.display().to_string(),
        reason: format!("drawing failed: {reason}"),
    };
    draw(SVGBackend::new(&svg, size).into_drawing_area(), chart).map_err(|e| fail(&svg, e))?;
    draw(BitMapBackend::new(&png, size).into_drawing_area(), chart).map_err(|e| fail(&png, e))?;
    Ok(())
}

/// The time histories of one launch: ξ2, Δ_A and Δ_D, sag and ξ̇3, as `DIR/launch-*.png/svg`.
pub fn time_histories(dir: &Path, launch: &crate::launch::Launch) -> Result<(), Error> {
    type Pick = fn(&crate::launch::Sample) -> f64;
    let s = &launch.summary;
    let title = |what: &str| {
        format!(
            "{what} ({} model, {}, {} kg)",
            s.model, s.thrust, s.rocket_mass_kg
        )
    };
    let curve = |label: &str, pick: Pick| Curve {
        label: label.into(),
        points: launch.series.iter().map(|p| (p.t, pick(p))).collect(),
    };
    let charts = [
        (
            "rocket-travel",
            title("Rocket travel along the ramp"),
            "ξ2 [m]",
            vec![curve("ξ2", |p| p.q[2])],
        ),
        (
            "ground-compression",
            title("Ground compression under the supports"),
            "Δ [mm]",
            vec![
                curve("Δ_A", |p| p.delta_a * 1e3),
                curve("Δ_D", |p| p.delta_d * 1e3),
            ],
        ),
        (
            "tip-deflection",
            title("Ramp-tip deflection"),
            "sag −ξ3 [mm]",
            vec![curve("sag", |p| -p.q[3] * 1e3)],
        ),
        (
            "tip-velocity",
            title("Ramp-tip deflection velocity"),
            "ξ̇3 [m/s]",
            vec![curve("ξ̇3", |p| p.dq[3])],
        ),
    ];
    for (name, title, y_label, curves) in charts {
        let chart = Chart {
            title,
            x_label: "time t [s]".into(),
            y_label: y_label.into(),
            curves,
        };
        save(&dir.join(format!("launch-{name}")), &chart)?;
    }
    Ok(())
}
