//! A polar chart of values against an azimuth, seen from above with the chassis' A end up:
//! azimuth 0 fires over the D end (down the page), 90° over the right side (to the right).
//! The radius grows with the value from an inner circle; circles mark limits (zero
//! compression: lift-off), so that a curve inside a limit's circle has crossed it.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::plots::{save_with, tick, Curve, Mark, COLOURS};
use crate::error::Error;

/// A polar chart: curves of (azimuth [deg], value).
pub struct Polar {
    /// Title.
    pub title: String,
    /// What the radius shows, with its unit.
    pub r_label: String,
    /// The curves, their points in order of azimuth.
    pub curves: Vec<Curve>,
    /// Circles at a value, with a label.
    pub limits: Vec<Mark>,
}

/// Where the smallest value sits: a fraction of the outer radius, so that the curves do not
/// meet in the centre.
const INNER: f64 = 0.2;

/// A round step for about `n` circles over `span`.
fn round_step(span: f64, n: f64) -> f64 {
    let raw = (span / n).max(f64::MIN_POSITIVE);
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * p)
}

fn draw_polar<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    chart: &Polar,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (width, height) = root.dim_in_pixel();
    let (plot, side) = root.split_horizontally(height.min(width) as i32);
    let values = chart
        .curves
        .iter()
        .flat_map(|c| c.points.iter().map(|p| p.1))
        .chain(chart.limits.iter().map(|m| m.at))
        .filter(|v| v.is_finite());
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let (lo, hi) = if !lo.is_finite() {
        (0.0, 1.0)
    } else if hi > lo {
        (lo, hi)
    } else {
        (
            lo - lo.abs().max(1e-12) * 0.1,
            hi + hi.abs().max(1e-12) * 0.1,
        )
    };
    let radius = |v: f64| INNER + (1.0 - INNER) * (v - lo) / (hi - lo);
    // The page's x to the right, y up; azimuth a at (sin a, −cos a).
    let at = |azimuth_deg: f64, v: f64| {
        let (s, c) = azimuth_deg.to_radians().sin_cos();
        let r = radius(v);
        (r * s, -r * c)
    };
    let mut ctx = ChartBuilder::on(&plot)
        .caption(&chart.title, ("sans-serif", 15))
        .margin(30)
        .build_cartesian_2d(-1.15..1.15, -1.15..1.15)
        .map_err(|e| err(&e))?;
    let circle = |r: f64| -> Vec<(f64, f64)> {
        (0..=180)
            .map(|k| {
                let a = (2 * k) as f64;
                let (s, c) = a.to_radians().sin_cos();
                (r * s, -r * c)
            })
            .collect()
    };
    let grey = BLACK.mix(0.25);
    let centred = |size| {
        TextStyle::from(("sans-serif", size).into_font()).pos(Pos::new(HPos::Center, VPos::Center))
    };
    // Circles at round values, each labelled on the 45° spoke.
    let step = round_step(hi - lo, 4.0);
    let mut v = (lo / step).ceil() * step;
    while v <= hi + 1e-9 * step {
        ctx.draw_series(LineSeries::new(circle(radius(v)), grey.stroke_width(1)))
            .map_err(|e| err(&e))?;
        let shown = if v.abs() < 1e-9 * step { 0.0 } else { v };
        ctx.draw_series(std::iter::once(Text::new(
            tick(&shown),
            at(135.0, v),
            ("sans-serif", 12),
        )))
        .map_err(|e| err(&e))?;
        v += step;
    }
    // Spokes every 30°, the four sides named.
    for k in 0..12 {
        let a = (30 * k) as f64;
        let (s, c) = a.to_radians().sin_cos();
        ctx.draw_series(LineSeries::new(
            [(INNER * s, -INNER * c), (s, -c)],
            grey.stroke_width(1),
        ))
        .map_err(|e| err(&e))?;
        let name = match k {
            0 => "0° over D".to_string(),
            3 => "90° right".to_string(),
            6 => "180° over A".to_string(),
            9 => "270° left".to_string(),
            _ => format!("{a:.0}°"),
        };
        ctx.draw_series(std::iter::once(Text::new(
            name,
            (1.09 * s, -1.09 * c),
            centred(13),
        )))
        .map_err(|e| err(&e))?;
    }
    for m in &chart.limits {
        let red = RGBColor(200, 0, 0);
        ctx.draw_series(DashedLineSeries::new(
            circle(radius(m.at)),
            5,
            4,
            red.stroke_width(2),
        ))
        .map_err(|e| err(&e))?;
        ctx.draw_series(std::iter::once(Text::new(
            m.label.clone(),
            at(0.0, m.at),
            ("sans-serif", 12).into_font().color(&red),
        )))
        .map_err(|e| err(&e))?;
    }
    for (i, curve) in chart.curves.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        ctx.draw_series(LineSeries::new(
            curve.points.iter().map(|(a, v)| at(*a, *v)),
            colour.stroke_width(2),
        ))
        .map_err(|e| err(&e))?;
        ctx.draw_series(
            curve
                .points
                .iter()
                .map(|(a, v)| Circle::new(at(*a, *v), 3, colour.filled())),
        )
        .map_err(|e| err(&e))?;
    }
    // The legend, and what the radius is.
    let font = ("sans-serif", 14).into_font();
    side.draw(&Text::new(chart.r_label.clone(), (8, 50), font.clone()))
        .map_err(|e| err(&e))?;
    side.draw(&Text::new(
        "seen from above, the A end up".to_string(),
        (8, 72),
        font.clone(),
    ))
    .map_err(|e| err(&e))?;
    for (i, curve) in chart.curves.iter().enumerate() {
        let y = 110 + 24 * i as i32;
        let colour = COLOURS[i % COLOURS.len()];
        side.draw(&PathElement::new(
            vec![(8, y), (34, y)],
            colour.stroke_width(2),
        ))
        .map_err(|e| err(&e))?;
        side.draw(&Text::new(curve.label.clone(), (40, y - 7), font.clone()))
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))
}

/// Draw a polar chart to `STEM.svg` and `STEM.png`; returns the two file names.
pub fn save_polar(stem: &Path, chart: &Polar) -> Result<[String; 2], Error> {
    save_with(
        stem,
        (1060, 760),
        |a| draw_polar(a, chart),
        |a| draw_polar(a, chart),
    )
}

#[cfg(test)]
mod tests {
    use super::round_step;

    #[test]
    fn circles_fall_on_round_values() {
        assert_eq!(round_step(8.0, 4.0), 2.0);
        assert_eq!(round_step(0.9, 4.0), 0.25);
        assert_eq!(round_step(130.0, 4.0), 50.0);
    }
}
