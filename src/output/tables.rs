//! Tables other tools read: the time series and the per-case summary rows as CSV.

use super::quantities::{cell, Quantity, VERDICTS};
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
/// summary quantity (`quantities::summary_quantities` of the model) and verdict, and an error
/// column.
pub fn summary_header(quantities: &[Quantity], case_columns: &[String]) -> Vec<String> {
    let mut h = vec!["case".to_string()];
    h.extend(case_columns.iter().cloned());
    h.extend(quantities.iter().map(|q| q.key.to_string()));
    h.extend(VERDICTS.iter().map(|v| v.key.to_string()));
    h.push("error".into());
    h
}

/// One row of a per-case summary table.
pub fn summary_row(
    quantities: &[Quantity],
    index: usize,
    case_values: &[f64],
    result: Result<&Summary, &Error>,
) -> Vec<String> {
    let mut row = vec![index.to_string()];
    row.extend(case_values.iter().map(|v| cell(Some(*v))));
    match result {
        Ok(s) => {
            row.extend(quantities.iter().map(|q| cell(q.value(s))));
            row.extend(VERDICTS.iter().map(|v| match (v.read)(s) {
                Some(b) => b.to_string(),
                None => String::new(),
            }));
            row.push(String::new());
        }
        Err(e) => {
            row.extend(std::iter::repeat_n(
                String::new(),
                quantities.len() + VERDICTS.len(),
            ));
            row.push(e.to_string());
        }
    }
    row
}

/// A CSV line of fields, quoted where needed.
/// Check the text of an earlier run's table (`cases.csv`, a sweep's `summary.csv`) before it
/// is resumed: its header must be `columns`, its rows numbered 0, 1, 2, … in the first
/// column. Returns how many complete rows it holds and the length in bytes they take (a torn
/// last line, from a killed run, is left out). `same` says what a resume must repeat.
pub fn complete_rows(
    text: &str,
    columns: &[String],
    path: &str,
    same: &str,
) -> Result<(u64, usize), Error> {
    let damaged = |reason: String| Error::File {
        path: path.to_string(),
        reason,
    };
    let header = csv_line(columns);
    if !text.starts_with(&header) {
        return Err(damaged(format!(
            "its columns are not those of this run: resume with the same {same}"
        )));
    }
    // Rows never hold a newline, so the complete ones end at the last; what follows it was
    // torn by a kill.
    let end = text.rfind('\n').map_or(0, |i| i + 1).max(header.len());
    let width = columns.len();
    let mut rows = 0u64;
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(&text.as_bytes()[header.len()..end]);
    for record in reader.records() {
        let ok = record.ok().is_some_and(|r| {
            r.len() == width && r.get(0).and_then(|f| f.parse::<u64>().ok()) == Some(rows)
        });
        if !ok {
            return Err(damaged(format!(
                "row {} is not case {rows} of this run; start afresh without `resume`",
                rows + 1
            )));
        }
        rows += 1;
    }
    Ok((rows, end))
}

pub fn csv_line(fields: &[String]) -> String {
    let mut w = csv::Writer::from_writer(vec![]);
    let _ = w.write_record(fields);
    let bytes = w.into_inner().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}
