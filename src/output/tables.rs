//! Tables other tools read: the time series and the per-case summary rows as CSV.

use super::quantities::{cell, SUMMARY, VERDICTS};
use crate::error::Error;
use crate::launch::{Series, Summary};

/// The time series as CSV: a header of column keys, then one row per instant.
pub fn series_csv(series: &Series) -> Result<String, Error> {
    let mut w = csv::Writer::from_writer(vec![]);
    let fail = |e: csv::Error| Error::File {
        path: "series".into(),
        reason: e.to_string(),
    };
    w.write_record(series.columns.iter().map(|c| c.key.as_str()))
        .map_err(fail)?;
    for row in &series.rows {
        w.write_record(row.iter().map(|v| format!("{v:e}")))
            .map_err(fail)?;
    }
    let bytes = w.into_inner().map_err(|e| Error::File {
        path: "series".into(),
        reason: e.to_string(),
    })?;
    Ok(String::from_utf8(bytes).expect("CSV of numbers is UTF-8"))
}

/// The header of a per-case summary table: the case index, the case's own columns, every
/// summary quantity and verdict, and an error column.
pub fn summary_header(case_columns: &[String]) -> Vec<String> {
    let mut h = vec!["case".to_string()];
    h.extend(case_columns.iter().cloned());
    h.extend(SUMMARY.iter().map(|q| q.key.to_string()));
    h.extend(VERDICTS.iter().map(|v| v.key.to_string()));
    h.push("error".into());
    h
}

/// One row of a per-case summary table.
pub fn summary_row(
    index: usize,
    case_values: &[f64],
    result: Result<&Summary, &Error>,
) -> Vec<String> {
    let mut row = vec![index.to_string()];
    row.extend(case_values.iter().map(|v| cell(Some(*v))));
    match result {
        Ok(s) => {
            row.extend(SUMMARY.iter().map(|q| cell((q.read)(s))));
            row.extend(VERDICTS.iter().map(|v| match (v.read)(s) {
                Some(b) => b.to_string(),
                None => String::new(),
            }));
            row.push(String::new());
        }
        Err(e) => {
            row.extend(std::iter::repeat_n(
                String::new(),
                SUMMARY.len() + VERDICTS.len(),
            ));
            row.push(e.to_string());
        }
    }
    row
}

/// A CSV line of fields, quoted where needed.
pub fn csv_line(fields: &[String]) -> String {
    let mut w = csv::Writer::from_writer(vec![]);
    let _ = w.write_record(fields);
    let bytes = w.into_inner().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}
