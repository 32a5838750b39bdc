//! Line charts in SVG and PNG, drawn in pure Rust (plotters with a bundled DejaVu Sans font:
//! no fontconfig, no freetype). The legend, or the colour scale of a family of curves, sits
//! in a margin of its own beside the plot, so that it never covers a curve; vertical markers
//! show events (a lift-off, an exit), horizontal lines limits (zero, the allowable deflection).

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::Error;

/// One curve: its legend, its points and, for a family, its colour on the scale (0..1).
pub struct Curve {
    /// Legend text.
    pub label: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Position on the chart's colour scale, if it has one.
    pub shade: Option<f64>,
}

/// A vertical or horizontal line with a label.
pub struct Mark {
    /// Where.
    pub at: f64,
    /// What it is.
    pub label: String,
}

/// The colour scale of a family: the key and the values at its ends.
pub struct Scale {
    /// What varies.
    pub label: String,
    /// Its smallest value.
    pub min: f64,
    /// Its largest value.
    pub max: f64,
}

/// A chart: title, axis labels with units, curves, marks.
pub struct Chart {
    /// Title.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// The curves.
    pub curves: Vec<Curve>,
    /// Vertical marks (events).
    pub events: Vec<Mark>,
    /// Horizontal marks (limits).
    pub limits: Vec<Mark>,
    /// Whether the y axis must include zero.
    pub include_zero: bool,
    /// The colour scale of a family of curves (otherwise a legend).
    pub scale: Option<Scale>,
}

impl Chart {
    /// A chart with its labels and curves, no marks.
    pub fn new(title: &str, x_label: &str, y_label: &str, curves: Vec<Curve>) -> Chart {
        Chart {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            curves,
            events: vec![],
            limits: vec![],
            include_zero: false,
            scale: None,
        }
    }
}

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("../../assets/DejaVuSans.ttf");
        // A bundled, known-good font: failure here is a broken checkout.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, bytes);
    });
}

/// Distinct colours for a handful of curves.
pub(super) const COLOURS: [RGBColor; 8] = [
    RGBColor(0, 90, 181),
    RGBColor(220, 50, 32),
    RGBColor(0, 150, 80),
    RGBColor(150, 60, 170),
    RGBColor(230, 140, 0),
    RGBColor(90, 90, 90),
    RGBColor(0, 170, 200),
    RGBColor(170, 120, 60),
];

/// A colour on a perceptually ordered scale (viridis, by its anchor colours).
pub fn shade(x: f64) -> RGBColor {
    const ANCHORS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let x = if x.is_finite() {
        x.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let f = x * (ANCHORS.len() - 1) as f64;
    let i = (f.floor() as usize).min(ANCHORS.len() - 2);
    let t = f - i as f64;
    let (a, b) = (ANCHORS[i], ANCHORS[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * t).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

fn range(values: impl Iterator<Item = f64>, include_zero: bool) -> (f64, f64) {
    let (mut lo, mut hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if include_zero {
        lo = lo.min(0.0);
        hi = hi.max(0.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        lo.abs().max(1e-12) * 0.1
    };
    (lo - pad, hi + pad)
}

/// A tick label: plain decimals in the everyday range, scientific notation outside it.
pub fn tick(v: &f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-3..1e5).contains(&a) {
        let s = format!("{v:.5}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.2e}")
    }
}

/// The tick labels of an axis spanning `span`: a tick within rounding of zero is 0 (not
/// "-1.39e-17").
pub fn ticks_over(span: f64) -> impl Fn(&f64) -> String {
    move |v: &f64| {
        if v.abs() <= 1e-9 * span.abs() {
            "0".into()
        } else {
            tick(v)
        }
    }
}

/// The caption's font size for a title on an area `width` pixels wide: 18 px, smaller for a
/// title that would not fit in one line (DejaVu Sans averages about 0.5 em a character), but
/// not below 11 px.
pub fn caption_size(title: &str, width: u32) -> u32 {
    let chars = title.chars().count().max(1) as f64;
    ((0.95 * width as f64 / (0.5 * chars)).floor() as u32).clamp(11, 18)
}

/// The tick labels of a count axis: whole numbers only.
pub fn count_tick(v: &f64) -> String {
    if (v - v.round()).abs() < 1e-9 {
        format!("{}", v.round() as i64)
    } else {
        String::new()
    }
}

fn colour(chart: &Chart, i: usize) -> RGBColor {
    match (&chart.scale, chart.curves[i].shade) {
        (Some(_), Some(s)) => shade(s),
        _ => COLOURS[i % COLOURS.len()],
    }
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, chart: &Chart) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (width, _) = root.dim_in_pixel();
    let (plot, side) = root.split_horizontally(width as i32 * 76 / 100);
    let caption = caption_size(&chart.title, width * 76 / 100);
    let xs = chart
        .curves
        .iter()
        .flat_map(|c| c.points.iter().map(|p| p.0))
        .chain(chart.events.iter().map(|m| m.at));
    let (x0, x1) = range(xs, false);
    let ys = chart
        .curves
        .iter()
        .flat_map(|c| c.points.iter().map(|p| p.1))
        .chain(chart.limits.iter().map(|m| m.at));
    let (y0, y1) = range(ys, chart.include_zero);
    let mut ctx = ChartBuilder::on(&plot)
        .caption(&chart.title, ("sans-serif", caption))
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(84)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(&e))?;
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .x_label_formatter(&ticks_over(x1 - x0))
        .y_label_formatter(&ticks_over(y1 - y0))
        .draw()
        .map_err(|e| err(&e))?;
    for m in &chart.limits {
        let style = BLACK.mix(0.6).stroke_width(1);
        ctx.draw_series(DashedLineSeries::new(
            vec![(x0, m.at), (x1, m.at)],
            6,
            4,
            style,
        ))
        .map_err(|e| err(&e))?;
        ctx.draw_series(std::iter::once(Text::new(
            m.label.clone(),
            (x0 + 0.01 * (x1 - x0), m.at),
            ("sans-serif", 12),
        )))
        .map_err(|e| err(&e))?;
    }
    // Labels of marks close together (an exit just after a lift-off, the multiples of two
    // periods) would overlap at one height: each mark nearer than a tenth of the axis to the
    // one before it drops a line.
    let mut events: Vec<&Mark> = chart.events.iter().collect();
    events.sort_by(|a, b| a.at.total_cmp(&b.at));
    let mut row = 0;
    let mut last = f64::NEG_INFINITY;
    for m in events {
        row = if m.at - last < 0.1 * (x1 - x0) {
            (row + 1) % 4
        } else {
            0
        };
        last = m.at;
        let style = RGBColor(200, 0, 0).stroke_width(1);
        ctx.draw_series(DashedLineSeries::new(
            vec![(m.at, y0), (m.at, y1)],
            4,
            4,
            style,
        ))
        .map_err(|e| err(&e))?;
        ctx.draw_series(std::iter::once(Text::new(
            m.label.clone(),
            (m.at, y1 - (0.04 + 0.05 * row as f64) * (y1 - y0)),
            ("sans-serif", 12).into_font().color(&RGBColor(200, 0, 0)),
        )))
        .map_err(|e| err(&e))?;
    }
    for (i, curve) in chart.curves.iter().enumerate() {
        let c = colour(chart, i);
        ctx.draw_series(LineSeries::new(
            curve.points.iter().copied(),
            c.stroke_width(2),
        ))
        .map_err(|e| err(&e))?;
    }
    draw_side(&side, chart).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}

/// The legend, or the colour scale, in the margin beside the plot.
fn draw_side<DB: DrawingBackend>(
    side: &DrawingArea<DB, Shift>,
    chart: &Chart,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let font = ("sans-serif", 13).into_font();
    if let Some(scale) = &chart.scale {
        side.draw(&Text::new(scale.label.clone(), (8, 40), font.clone()))?;
        let (top, bottom) = (70, 470);
        for y in top..bottom {
            let x = 1.0 - (y - top) as f64 / (bottom - top) as f64;
            side.draw(&Rectangle::new([(10, y), (34, y + 1)], shade(x).filled()))?;
        }
        side.draw(&Text::new(tick(&scale.max), (42, top), font.clone()))?;
        side.draw(&Text::new(
            tick(&scale.min),
            (42, bottom - 12),
            font.clone(),
        ))?;
        let mid = 0.5 * (scale.min + scale.max);
        side.draw(&Text::new(
            tick(&mid),
            (42, (top + bottom) / 2),
            font.clone(),
        ))?;
        side.draw(&Text::new(
            format!("{} curves", chart.curves.len()),
            (8, bottom + 24),
            font,
        ))?;
        return Ok(());
    }
    for (i, curve) in chart.curves.iter().enumerate().take(24) {
        let y = 50 + 22 * i as i32;
        let c = colour(chart, i);
        side.draw(&PathElement::new(vec![(8, y), (34, y)], c.stroke_width(2)))?;
        side.draw(&Text::new(curve.label.clone(), (40, y - 7), font.clone()))?;
    }
    if chart.curves.len() > 24 {
        let y = 50 + 22 * 24;
        side.draw(&Text::new(
            format!("… {} curves in all", chart.curves.len()),
            (8, y),
            font,
        ))?;
    }
    Ok(())
}

/// Draw a chart to `STEM.svg` and `STEM.png`; returns the two file names.
pub fn save(stem: &Path, chart: &Chart) -> Result<[String; 2], Error> {
    save_with(stem, (1100, 620), |a| draw(a, chart), |a| draw(a, chart))
}

/// Draw one picture with both backends into `STEM.svg` and `STEM.png`.
pub(super) fn save_with(
    stem: &Path,
    size: (u32, u32),
    svg_draw: impl FnOnce(DrawingArea<SVGBackend, Shift>) -> Result<(), String>,
    png_draw: impl FnOnce(DrawingArea<BitMapBackend, Shift>) -> Result<(), String>,
) -> Result<[String; 2], Error> {
    register_font();
    let svg = stem.with_extension("svg");
    let png = stem.with_extension("png");
    let fail = |path: &Path, reason: String| Error::File {
        path: path.display().to_string(),
        reason: format!("drawing failed: {reason}"),
    };
    svg_draw(SVGBackend::new(&svg, size).into_drawing_area()).map_err(|e| fail(&svg, e))?;
    let mut pixels = vec![0u8; 3 * size.0 as usize * size.1 as usize];
    png_draw(BitMapBackend::with_buffer(&mut pixels, size).into_drawing_area())
        .map_err(|e| fail(&png, e))?;
    write_png(&png, size, &pixels).map_err(|e| fail(&png, e))?;
    let name = |p: &Path| {
        p.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    };
    Ok([name(&svg), name(&png)])
}

/// Encode RGB pixels as a PNG file (with the `png` crate: plotters' own encoder would bring
/// in the whole `image` crate, a third of the build's dependencies' time).
fn write_png(path: &Path, (width, height): (u32, u32), rgb: &[u8]) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    // Figures are mostly flat colour: the best deflate with adaptive filters makes them a
    // third of the default's size, for a few milliseconds each.
    encoder.set_compression(png::Compression::Best);
    encoder.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(rgb).map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())
}

/// A horizontal bar chart (a tornado chart when the bars are sorted by size): one labelled
/// bar per row, top first, positive and negative in two colours.
pub struct Bars {
    /// Title.
    pub title: String,
    /// The value axis label with unit.
    pub x_label: String,
    /// The bars, top first: label and value.
    pub bars: Vec<(String, f64)>,
}

fn draw_bars<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, chart: &Bars) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let n = chart.bars.len().max(1) as i32;
    let (x0, x1) = range(chart.bars.iter().map(|b| b.1), true);
    let labels: Vec<String> = chart.bars.iter().map(|b| b.0.clone()).collect();
    let mut ctx = ChartBuilder::on(&root)
        .caption(
            &chart.title,
            (
                "sans-serif",
                caption_size(&chart.title, root.dim_in_pixel().0),
            ),
        )
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(230)
        .build_cartesian_2d(x0..x1, (0..n).into_segmented())
        .map_err(|e| err(&e))?;
    // Row 0 at the top: the segment of row i is n − 1 − i.
    let label = |v: &SegmentValue<i32>| match v {
        SegmentValue::CenterOf(i) | SegmentValue::Exact(i) => labels
            .get((n - 1 - i) as usize)
            .cloned()
            .unwrap_or_default(),
        SegmentValue::Last => String::new(),
    };
    ctx.configure_mesh()
        .disable_y_mesh()
        .x_desc(&chart.x_label)
        .y_labels(n as usize)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .x_label_formatter(&ticks_over(x1 - x0))
        .y_label_formatter(&label)
        .draw()
        .map_err(|e| err(&e))?;
    let (up, down) = (RGBColor(0, 90, 181), RGBColor(220, 50, 32));
    ctx.draw_series(chart.bars.iter().enumerate().map(|(i, (_, v))| {
        let row = n - 1 - i as i32;
        let colour = if *v >= 0.0 { up } else { down };
        let mut bar = Rectangle::new(
            [
                (0.0, SegmentValue::Exact(row)),
                (*v, SegmentValue::Exact(row + 1)),
            ],
            colour.filled(),
        );
        bar.set_margin(4, 4, 0, 0);
        bar
    }))
    .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}

/// Draw a bar chart to `STEM.svg` and `STEM.png`; returns the two file names.
pub fn save_bars(stem: &Path, chart: &Bars) -> Result<[String; 2], Error> {
    let size = (1000, 120 + 34 * chart.bars.len().max(1) as u32);
    save_with(stem, size, |a| draw_bars(a, chart), |a| draw_bars(a, chart))
}

/// A histogram: bins (from, to, count), with vertical marks (quantiles, limits).
pub struct Histogram {
    /// Title.
    pub title: String,
    /// The value axis label with unit.
    pub x_label: String,
    /// The bins, in increasing value.
    pub bins: Vec<(f64, f64, u64)>,
    /// Vertical marks.
    pub marks: Vec<Mark>,
}

fn draw_histogram<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    chart: &Histogram,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let xs = chart
        .bins
        .iter()
        .flat_map(|b| [b.0, b.1])
        .chain(chart.marks.iter().map(|m| m.at));
    let (x0, x1) = range(xs, false);
    let top = chart.bins.iter().map(|b| b.2).max().unwrap_or(1).max(1) as f64 * 1.1;
    let mut ctx = ChartBuilder::on(&root)
        .caption(
            &chart.title,
            (
                "sans-serif",
                caption_size(&chart.title, root.dim_in_pixel().0),
            ),
        )
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(84)
        .build_cartesian_2d(x0..x1, 0.0..top)
        .map_err(|e| err(&e))?;
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc("cases")
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .x_label_formatter(&ticks_over(x1 - x0))
        .y_label_formatter(&count_tick)
        .draw()
        .map_err(|e| err(&e))?;
    ctx.draw_series(chart.bins.iter().map(|(a, b, c)| {
        Rectangle::new(
            [(*a, 0.0), (*b, *c as f64)],
            RGBColor(0, 90, 181).mix(0.7).filled(),
        )
    }))
    .map_err(|e| err(&e))?;
    for m in &chart.marks {
        ctx.draw_series(DashedLineSeries::new(
            vec![(m.at, 0.0), (m.at, top)],
            4,
            4,
            RGBColor(200, 0, 0).stroke_width(1),
        ))
        .map_err(|e| err(&e))?;
        ctx.draw_series(std::iter::once(Text::new(
            m.label.clone(),
            (m.at, top * 0.97),
            ("sans-serif", 12).into_font().color(&RGBColor(200, 0, 0)),
        )))
        .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))
}

/// Draw a histogram to `STEM.svg` and `STEM.png`; returns the two file names.
pub fn save_histogram(stem: &Path, chart: &Histogram) -> Result<[String; 2], Error> {
    save_with(
        stem,
        (1000, 560),
        |a| draw_histogram(a, chart),
        |a| draw_histogram(a, chart),
    )
}
