//! PNG plots with plotters; the font ships with mouthsync (DejaVu Sans, licence beside it), so no
//! system fonts are read.

use crate::error::{Error, Result};
use crate::labels::StateSpan;
use crate::phones::phone_name;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

/// Registers the bundled font as "sans-serif" (once per process).
pub fn register_font() {
    REGISTER.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

fn plot_err<E: std::fmt::Display>(e: E) -> Error {
    Error::Invalid(format!("plot: {e}"))
}

/// Waveform (top) and spectrogram (bottom) of an audio file with the phone boundaries of
/// `labels` drawn over both and the phone names written between them.
pub fn alignment_png(audio: &Path, labels: &[StateSpan], title: &str, out: &Path) -> Result<()> {
    register_font();
    let a = mouthsync_audio::load_16k(audio)?;
    let x = &a.samples;
    let n_frames = labels.last().map_or(0, |l| l.end);
    // Spectrogram: 512-point FFT of 25 ms Hamming frames every 10 ms, log magnitude.
    let mut planner = realfft::RealFftPlanner::<f32>::new();
    let fft = planner.plan_fft_forward(512);
    let win: Vec<f32> = (0..400)
        .map(|i| 0.54 - 0.46 * (2.0 * std::f32::consts::PI * i as f32 / 399.0).cos())
        .collect();
    let mut spec: Vec<Vec<f32>> = Vec::with_capacity(n_frames);
    let mut buf = vec![0.0f32; 512];
    let mut out_c = fft.make_output_vec();
    for t in 0..n_frames {
        buf.iter_mut().for_each(|v| *v = 0.0);
        for i in 0..400 {
            buf[i] = x.get(t * 160 + i).copied().unwrap_or(0.0) * win[i];
        }
        fft.process(&mut buf, &mut out_c).map_err(plot_err)?;
        spec.push(out_c.iter().map(|c| (c.norm() + 1e-6).ln()).collect());
    }
    let (lo, hi) = spec
        .iter()
        .flatten()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
    let lo = lo.max(hi - 10.0);
    let dur = n_frames as f64 / 100.0;

    let backend = BitMapBackend::new(out, (1400, 700));
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(plot_err)?;
    let root = root
        .titled(title, ("sans-serif", 22))
        .map_err(plot_err)?;
    let (top, bottom) = root.split_vertically(250);

    let amp = x.iter().fold(0.0f32, |m, v| m.max(v.abs())).max(1e-6) as f64;
    let mut wave = ChartBuilder::on(&top)
        .margin(8)
        .x_label_area_size(20)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..dur, -amp..amp)
        .map_err(plot_err)?;
    wave.configure_mesh()
        .disable_mesh()
        .y_desc("amplitude")
        .draw()
        .map_err(plot_err)?;
    let step = (x.len() / 4000).max(1);
    wave.draw_series(LineSeries::new(
        x.iter()
            .enumerate()
            .step_by(step)
            .map(|(i, v)| (i as f64 / 16000.0, *v as f64)),
        BLUE.stroke_width(1),
    ))
    .map_err(plot_err)?;

    let mut sp = ChartBuilder::on(&bottom)
        .margin(8)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..dur, 0.0..8000.0)
        .map_err(plot_err)?;
    sp.configure_mesh()
        .disable_mesh()
        .x_desc("time (s)")
        .y_desc("Hz")
        .draw()
        .map_err(plot_err)?;
    let bins = 257;
    sp.draw_series(spec.iter().enumerate().flat_map(|(t, col)| {
        (0..bins / 2).map(move |b2| {
            let b = b2 * 2;
            let v = ((col[b].max(col[b + 1]) - lo) / (hi - lo)).clamp(0.0, 1.0) as f64;
            let g = (255.0 * (1.0 - v)) as u8;
            Rectangle::new(
                [
                    (t as f64 / 100.0, b as f64 * 8000.0 / 256.0),
                    ((t + 1) as f64 / 100.0, (b + 2) as f64 * 8000.0 / 256.0),
                ],
                RGBColor(g, g, g).filled(),
            )
        })
    }))
    .map_err(plot_err)?;

    // Phone boundaries (state 0 starts a phone) and names.
    for l in labels.iter().filter(|l| l.state == 0) {
        let t0 = l.start as f64 / 100.0;
        let end = labels
            .iter()
            .skip_while(|m| m.start < l.start)
            .skip(1)
            .find(|m| m.state == 0)
            .map_or(n_frames, |m| m.start);
        let mid = (l.start + end) as f64 / 200.0;
        for chart_wave in [true, false] {
            let style = RED.stroke_width(1);
            if chart_wave {
                wave.draw_series(LineSeries::new([(t0, -amp), (t0, amp)], style))
                    .map_err(plot_err)?;
            } else {
                sp.draw_series(LineSeries::new([(t0, 0.0), (t0, 8000.0)], style))
                    .map_err(plot_err)?;
            }
        }
        wave.draw_series(std::iter::once(Text::new(
            phone_name(l.phone).to_string(),
            (mid, amp * 0.85),
            ("sans-serif", 14).into_font().color(&RED),
        )))
        .map_err(plot_err)?;
    }
    root.present().map_err(plot_err)?;
    Ok(())
}
