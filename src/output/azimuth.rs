//! The polar figures of a sweep over an azimuth (a key in degrees, such as `azimuth_deg`):
//! each support's smallest compression (its margin against lift-off) and its largest force,
//! against the azimuth. They are read from the sweep's own table, so that a resumed sweep's
//! figures hold every case, and what they show is what other tools read.

use super::plots::{Curve, Mark};
use super::polar::Polar;
use crate::error::Error;

/// A support's columns in the table: `<prefix><support><suffix>`, each support's own where an
/// end has more than one (`a_left`), else the ends' (`a`, `d`).
fn support_columns(header: &[String], prefix: &str, suffix: &str) -> Vec<(String, usize)> {
    let found: Vec<(String, usize)> = header
        .iter()
        .enumerate()
        .filter_map(|(i, h)| {
            let name = h.strip_prefix(prefix)?.strip_suffix(suffix)?;
            (!name.contains("_time")).then(|| (name.to_string(), i))
        })
        .collect();
    let sided: Vec<(String, usize)> = found
        .iter()
        .filter(|(n, _)| n.contains('_'))
        .cloned()
        .collect();
    if sided.is_empty() {
        found
    } else {
        sided
    }
}

/// The two polar figures (stem, chart) of a sweep's table (`summary.csv`'s text) over `key`;
/// none if the table has no support columns or no case ran.
pub fn azimuth_figures(table: &str, key: &str) -> Result<Vec<(String, Polar)>, Error> {
    let fail = |e: csv::Error| Error::File {
        path: "summary.csv".into(),
        reason: e.to_string(),
    };
    let mut reader = csv::Reader::from_reader(table.as_bytes());
    let header: Vec<String> = reader
        .headers()
        .map_err(fail)?
        .iter()
        .map(str::to_string)
        .collect();
    let Some(angle) = header.iter().position(|h| h == key) else {
        return Ok(vec![]);
    };
    let rows: Vec<csv::StringRecord> = reader.records().collect::<Result<_, _>>().map_err(fail)?;
    let number = |row: &csv::StringRecord, i: usize| row.get(i).and_then(|c| c.parse::<f64>().ok());
    let curves = |prefix: &str, suffix: &str, scale: f64| -> Vec<Curve> {
        support_columns(&header, prefix, suffix)
            .into_iter()
            .map(|(name, i)| {
                let mut points: Vec<(f64, f64)> = rows
                    .iter()
                    .filter_map(|r| Some((number(r, angle)?, number(r, i)? * scale)))
                    .collect();
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
                Curve {
                    label: format!("support {name}"),
                    points,
                    shade: None,
                }
            })
            .filter(|c| !c.points.is_empty())
            .collect()
    };
    let mut out = vec![];
    let compression = curves("min_ground_compression_", "_m", 1e3);
    if !compression.is_empty() {
        out.push((
            "sweep-polar-compression".to_string(),
            Polar {
                title: format!(
                    "Smallest ground compression of each support against {key}: inside the red circle it lifts off"
                ),
                r_label: "smallest compression [mm]".into(),
                curves: compression,
                limits: vec![Mark {
                    at: 0.0,
                    label: "lift-off".into(),
                }],
            },
        ));
    }
    let force = curves("max_support_force_", "_n", 1e-3);
    if !force.is_empty() {
        out.push((
            "sweep-polar-force".to_string(),
            Polar {
                title: format!("Largest force of the ground on each support against {key}"),
                r_label: "largest support force [kN]".into(),
                curves: force,
                limits: vec![],
            },
        ));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::azimuth_figures;

    #[test]
    fn each_sided_support_is_a_curve_in_order_of_azimuth() {
        let table = "case,azimuth_deg,min_ground_compression_a_m,min_ground_compression_a_time_s,min_ground_compression_a_left_m,min_ground_compression_a_right_m,max_support_force_a_n,error\n\
            0,90,0.004,0.1,0.004,0.005,1000,\n\
            1,0,0.005,0.1,0.006,0.005,2000,\n\
            2,45,,,,,,failed\n";
        let figures = azimuth_figures(table, "azimuth_deg").unwrap();
        let (stem, compression) = &figures[0];
        assert_eq!(stem, "sweep-polar-compression");
        let labels: Vec<&str> = compression
            .curves
            .iter()
            .map(|c| c.label.as_str())
            .collect();
        assert_eq!(labels, ["support a_left", "support a_right"]);
        assert_eq!(compression.curves[0].points, [(0.0, 6.0), (90.0, 4.0)]);
        // A model with one support at each end draws the ends.
        assert_eq!(figures[1].1.curves[0].label, "support a");
        assert_eq!(figures[1].1.curves[0].points, [(0.0, 2.0), (90.0, 1.0)]);
    }
}
