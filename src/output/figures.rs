//! The figures of one launch, from the plots table: each a chart of series columns, with the
//! lift-off and the contact changes marked and the allowable deflection drawn.

use super::plots::{Chart, Curve, Mark};
use super::quantities::{Plot, PLOTS};
use crate::launch::{Launch, Series};

/// The events of a launch worth marking on its time histories.
pub fn events(launch: &Launch) -> Vec<Mark> {
    let s = &launch.summary;
    let mut marks = vec![];
    if let Some(l) = &s.lift_off {
        marks.push(Mark {
            at: l.time_s,
            label: format!("lift-off {}", l.support),
        });
    }
    for c in s.contact_changes.iter().skip(1) {
        let what = if c.in_contact { "lands" } else { "leaves" };
        marks.push(Mark {
            at: c.time_s,
            label: format!("{} {what}", c.support),
        });
    }
    if let Some(t) = s.exit_time_s {
        marks.push(Mark {
            at: t,
            label: "exit".into(),
        });
    }
    marks
}

/// The curves of one plot of the table from a series (a launch's, a salvo's): each line's
/// column against time, in the plot's scale; None if the series lacks a column.
pub fn curves(plot: &Plot, series: &Series) -> Option<Vec<Curve>> {
    plot.lines
        .iter()
        .map(|line| {
            let points = series.pairs(line.column)?;
            Some(Curve {
                label: line.legend.into(),
                points: points.iter().map(|(t, v)| (*t, v * plot.scale)).collect(),
                shade: None,
            })
        })
        .collect()
}

/// The chart of one plot of the table for a launch, if the launch's series has its columns.
pub fn chart(plot: &Plot, launch: &Launch, subtitle: &str) -> Option<Chart> {
    let allowable = launch.summary.allowables.allowable_tip_deflection_m;
    let curves = curves(plot, &launch.series)?;
    let mut chart = Chart::new(
        &format!("{} ({subtitle})", plot.title),
        "time t [s]",
        plot.y_label,
        curves,
    );
    chart.include_zero = plot.include_zero;
    chart.events = events(launch);
    if plot.allowable {
        for sign in [1.0, -1.0] {
            chart.limits.push(Mark {
                at: sign * allowable * plot.scale,
                label: "allowable".into(),
            });
        }
    }
    Some(chart)
}

/// Every figure of a launch the model's series supports: (file stem, chart).
pub fn time_histories(launch: &Launch) -> Vec<(&'static str, Chart)> {
    let s = &launch.summary;
    let subtitle = match s.rocket_mass_kg {
        Some(m) => format!("{} model, {}, {m} kg", s.model, s.thrust),
        None => format!("{} model, {}", s.model, s.thrust),
    };
    let mut charts: Vec<(&'static str, Chart)> = PLOTS
        .iter()
        .filter_map(|p| Some((p.name, chart(p, launch, &subtitle)?)))
        .collect();
    if let Some(diagram) = moment_diagram(launch, &subtitle) {
        charts.push(("ramp-bending-moment-diagram", diagram));
    }
    charts
}

/// The ramp's bending-moment diagram at rest and at the instant of its largest magnitude,
/// the cylinder marked where the moment's slope (the shear) jumps.
pub fn moment_diagram(launch: &Launch, subtitle: &str) -> Option<Chart> {
    let d = launch.summary.ramp_bending_moment_diagram.as_ref()?;
    let curve = |label: String, values: &[f64]| Curve {
        label,
        points: d
            .position_m
            .iter()
            .zip(values)
            .map(|(x, m)| (*x, m * 1e-3))
            .collect(),
        shade: None,
    };
    let curves = vec![
        curve("at rest".into(), &d.at_rest_n_m),
        curve(
            format!("at t = {:.4} s (largest |M|)", d.peak_time_s),
            &d.at_peak_n_m,
        ),
    ];
    let mut chart = Chart::new(
        &format!("Bending moment along the ramp ({subtitle})"),
        "position along the ramp from the pivot λ [m]",
        "bending moment M [kN m] (negative: hogging)",
        curves,
    );
    chart.include_zero = true;
    // The cylinder is where the position repeats (the values on both sides of it).
    if let Some(w) = d.position_m.windows(2).find(|w| w[0] == w[1]) {
        chart.events.push(Mark {
            at: w[0],
            label: "cylinder".into(),
        });
    }
    Some(chart)
}
