//! WER against SNR as a PNG (plotters, bundled DejaVu Sans: no system fonts are read).

use crate::error::{AvsrError, Result};
use crate::experiment::Table;
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

/// Registers the bundled font as "sans-serif" (once per process).
pub fn register_font() {
    REGISTER.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

fn perr<E: std::fmt::Display>(e: E) -> AvsrError {
    AvsrError::Plot(e.to_string())
}

const COLOURS: [RGBColor; 6] = [
    RGBColor(0, 0, 0),
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
];

/// Draws one line per system (WER % against SNR dB; a clean column, if any, is left out) into
/// a 900×600 PNG at `out`.
pub fn plot_wer(table: &Table, out: &Path) -> Result<()> {
    register_font();
    let cols: Vec<usize> = (0..table.snrs_db.len())
        .filter(|&c| table.snrs_db[c].is_finite())
        .collect();
    if cols.is_empty() || table.rows.is_empty() {
        return Err(AvsrError::EmptyData("nothing to plot".into()));
    }
    let xs: Vec<f64> = cols.iter().map(|&c| table.snrs_db[c]).collect();
    let (xmin, xmax) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let (xmin, xmax) = if xmax > xmin {
        (xmin - 1.0, xmax + 1.0)
    } else {
        (xmin - 5.0, xmax + 5.0)
    };
    let ymax = table
        .rows
        .iter()
        .flat_map(|r| cols.iter().filter_map(|&c| r.cells.get(c).map(|x| x.wer)))
        .fold(0.0f64, f64::max);
    let ymax = (ymax * 1.15).max(1.0);
    let root = BitMapBackend::new(out, (900, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(perr)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "AVSR under babble noise: WER against SNR",
            ("sans-serif", 24),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(xmin..xmax, 0.0..ymax)
        .map_err(perr)?;
    chart
        .configure_mesh()
        .x_desc("SNR (dB)")
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_desc("WER (%)")
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .draw()
        .map_err(perr)?;
    for (i, r) in table.rows.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        let pts: Vec<(f64, f64)> = cols
            .iter()
            .filter_map(|&c| r.cells.get(c).map(|x| (table.snrs_db[c], x.wer)))
            .collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), colour.stroke_width(2)))
            .map_err(perr)?
            .label(r.system.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
        chart
            .draw_series(pts.iter().map(|&p| Circle::new(p, 4, colour.filled())))
            .map_err(perr)?;
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 16))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(perr)?;
    root.present().map_err(perr)?;
    Ok(())
}
