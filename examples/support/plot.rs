//! The benchmark's plots, drawn with plotters into an RGB buffer and written as PNG with the png crate: the cost
//! of a frame against the work (one line per back end) and the time/error trade-off of every setting on every
//! scene (small multiples, one panel per scene, each point labelled by its setting).
//!
//! The text is drawn with DejaVu Sans, read at run time from the system (Debian's fonts-dejavu-core) and handed
//! to plotters' ab_glyph renderer, so that no font-kit/fontconfig is needed.

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Where Debian's fonts-dejavu-core puts the regular and bold faces.
const FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
const FONT_BOLD: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

/// Registers DejaVu Sans (regular and bold) as plotters' "sans-serif"; an error with the apt-get hint when the
/// font file is missing. Call once before drawing.
pub fn register_fonts() -> Result<(), String> {
    for (path, style) in [(FONT, FontStyle::Normal), (FONT_BOLD, FontStyle::Bold)] {
        let bytes = std::fs::read(path)
            .map_err(|e| format!("cannot read the font {path}: {e} (install it: apt-get install fonts-dejavu-core)"))?;
        // plotters keeps the font for the rest of the run: leak the bytes once.
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font("sans-serif", style, bytes)
            .map_err(|_| format!("{path} is not a font plotters can read"))?;
    }
    Ok(())
}

/// One line of a cost plot: a back end's (x, ms per frame) points, in increasing x.
pub struct Series {
    /// The back end's name, shown in the legend.
    pub name: String,
    /// (work, ms per frame).
    pub points: Vec<(f64, f64)>,
}

/// How a cost plot's x axis is scaled and labelled.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum XAxis {
    /// Logarithmic, labelled with powers of ten (10², 10³ ...).
    LogPowers,
    /// Logarithmic in pixels per frame (x is side²), ticks at the points' x labelled as side² (1024²).
    LogSquares,
    /// Linear, integer labels.
    Linear,
}

/// A back end's colour and marker, the same in every plot: softgl blue, llvmpipe orange, TinyGL green, others
/// from a fixed list.
fn backend_color(name: &str, i: usize) -> RGBColor {
    match name {
        "softgl" => RGBColor(31, 119, 180),
        "llvmpipe" => RGBColor(255, 127, 14),
        "TinyGL" => RGBColor(44, 160, 44),
        _ => PALETTE[(i + 3) % PALETTE.len()],
    }
}

/// Ten colours that stay apart (the "category10" list).
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("plotting: {e:?}")
}

/// A power of ten as 10 followed by superscript digits (10⁴); other values as plain numbers.
fn power_label(v: f64) -> String {
    let e = v.log10().round();
    if (v - 10f64.powf(e)).abs() > 1e-6 * v {
        return format!("{v}");
    }
    let sup = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let digits: String = (e as i64).to_string().chars().map(|c| sup[c.to_digit(10).unwrap_or(0) as usize]).collect();
    format!("10{digits}")
}

/// A millisecond tick label: no trailing zeros, at most two decimals.
fn ms_label(v: f64) -> String {
    if v >= 10.0 {
        format!("{v:.0}")
    } else if v >= 1.0 {
        format!("{v:.1}").trim_end_matches(".0").to_string()
    } else {
        format!("{v:.2}").trim_end_matches('0').to_string()
    }
}

/// Tick values m × 10ᵏ within [lo, hi]: m = 1 over more than four decades, 1 and 3 over more than two, else 1, 2
/// and 5 (and 1.5, 3, 7 too when that gives fewer than four).
fn ticks_125(lo: f64, hi: f64) -> Vec<f64> {
    let pick = |mantissas: &[f64]| {
        let mut v = Vec::new();
        let mut e = lo.log10().floor() as i32 - 1;
        while 10f64.powi(e) <= hi {
            for m in mantissas {
                let t = m * 10f64.powi(e);
                if t >= lo && t <= hi {
                    v.push(t);
                }
            }
            e += 1;
        }
        v
    };
    let decades = (hi / lo).log10();
    let v = if decades > 4.0 {
        pick(&[1.0])
    } else if decades > 2.0 {
        pick(&[1.0, 3.0])
    } else {
        pick(&[1.0, 2.0, 5.0])
    };
    if v.len() >= 4 { v } else { pick(&[1.0, 1.5, 2.0, 3.0, 5.0, 7.0]) }
}

/// The smallest and largest of `v`, widened by `factor` on both sides (for log axes).
fn log_range(v: impl Iterator<Item = f64>, factor: f64) -> Option<(f64, f64)> {
    let (lo, hi) =
        v.filter(|x| x.is_finite() && *x > 0.0).fold((f64::INFINITY, 0f64), |(a, b), x| (a.min(x), b.max(x)));
    (hi > 0.0).then(|| (lo / factor, hi * factor))
}

/// Draws ms per frame against the work of a sweep, one line with markers per back end: log–log, or linear–linear
/// for `XAxis::Linear`. Writes a `width`×`height` PNG to `path`.
pub fn cost_plot(
    path: &Path,
    title: &str,
    x_desc: &str,
    axis: XAxis,
    series: &[Series],
    (width, height): (u32, u32),
) -> Result<(), String> {
    let mut buf = vec![255u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let all = || series.iter().flat_map(|s| s.points.iter());
        let (ylo, yhi) = log_range(all().map(|p| p.1), 1.5).ok_or(format!("{title}: no points"))?;
        let mut chart = ChartBuilder::on(&root);
        chart.caption(title, ("sans-serif", 26).into_font().style(FontStyle::Bold)).margin(18);
        chart.x_label_area_size(55).y_label_area_size(75);
        let label_font = ("sans-serif", 18).into_font();
        let desc_font = ("sans-serif", 20).into_font();
        let ylog = (ylo..yhi).log_scale().with_key_points(ticks_125(ylo, yhi));
        if axis == XAxis::Linear {
            let xlo = all().map(|p| p.0).fold(f64::INFINITY, f64::min);
            let xhi = all().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
            // Linear in y too, from 0: the cost of a light is an increment per light.
            let ymax = all().map(|p| p.1).fold(0.0, f64::max) * 1.1;
            let mut c = chart.build_cartesian_2d(xlo - 0.3..xhi + 0.3, 0.0..ymax).map_err(err)?;
            c.configure_mesh()
                .x_desc(x_desc)
                .y_desc("ms per frame")
                .x_labels((xhi - xlo) as usize + 1)
                .x_label_formatter(&|v| format!("{v:.0}"))
                .y_label_formatter(&|v| ms_label(*v))
                .label_style(label_font)
                .axis_desc_style(desc_font)
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(err)?;
            draw_lines(&mut c, series)?;
        } else {
            let (xlo, xhi) = log_range(all().map(|p| p.0), 1.3).ok_or(format!("{title}: no points"))?;
            let ticks: Vec<f64> = if axis == XAxis::LogSquares {
                let mut t: Vec<f64> = all().map(|p| p.0).collect();
                t.sort_by(f64::total_cmp);
                t.dedup();
                t
            } else {
                (0..20).map(|e| 10f64.powi(e)).filter(|t| (xlo..=xhi).contains(t)).collect()
            };
            let xlog = (xlo..xhi).log_scale().with_key_points(ticks);
            let mut c = chart.build_cartesian_2d(xlog, ylog).map_err(err)?;
            let fmt = move |v: &f64| match axis {
                XAxis::LogSquares => format!("{:.0}²", v.sqrt()),
                _ => power_label(*v),
            };
            c.configure_mesh()
                .x_desc(x_desc)
                .y_desc("ms per frame (log)")
                .x_label_formatter(&fmt)
                .y_label_formatter(&|v| ms_label(*v))
                .label_style(label_font)
                .axis_desc_style(desc_font)
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(err)?;
            draw_lines(&mut c, series)?;
        }
        root.present().map_err(err)?;
    }
    write_png(path, &buf, width, height)
}

/// The lines, markers and legend of a cost plot.
fn draw_lines<'a, X, Y>(
    c: &mut ChartContext<'a, BitMapBackend<'a>, Cartesian2d<X, Y>>,
    series: &[Series],
) -> Result<(), String>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    for (i, s) in series.iter().enumerate() {
        let color = backend_color(&s.name, i);
        let pts: Vec<(f64, f64)> = s.points.iter().copied().filter(|p| p.1.is_finite() && p.1 > 0.0).collect();
        c.draw_series(LineSeries::new(pts.iter().copied(), color.stroke_width(3)))
            .map_err(err)?
            .label(s.name.as_str())
            .legend(move |(x, y)| {
                EmptyElement::at((x, y))
                    + PathElement::new(vec![(-12, 0), (12, 0)], color.stroke_width(3))
                    + Circle::new((0, 0), 5, color.filled())
            });
        c.draw_series(pts.iter().map(|&p| Circle::new(p, 5, color.filled()))).map_err(err)?;
    }
    c.configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .label_font(("sans-serif", 20))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .margin(12)
        .draw()
        .map_err(err)?;
    Ok(())
}

/// One point of the trade-off plot: a setting's time and error on a scene.
pub struct TradeoffPoint {
    /// The setting's short label, drawn beside the point.
    pub label: String,
    /// Index into the setting list given to `tradeoff_plot` (its colour).
    pub setting: usize,
    /// Median ms per frame.
    pub ms: f64,
    /// PSNR in dB; infinite for an identical image.
    pub psnr: f64,
}

/// One panel of the trade-off plot.
pub struct TradeoffPanel {
    /// The scene's name, the panel's title.
    pub scene: String,
    /// What the PSNR is measured against ("exact" or "llvmpipe"), shown in the title.
    pub against: String,
    /// The points, one per setting that ran.
    pub points: Vec<TradeoffPoint>,
}

/// PSNR axis: finite values are clipped to [`PSNR_LO`, `PSNR_HI`]; an identical image (∞) is drawn in the band
/// above, at `PSNR_INF`.
const PSNR_LO: f64 = 10.0;
const PSNR_HI: f64 = 115.0;
const PSNR_INF: f64 = 131.0;
const PSNR_TOP: f64 = 147.0;

/// Draws the time/error trade-off as small multiples: one panel per scene in a grid of `cols` columns, x = ms
/// per frame (log, each panel its own range), y = PSNR dB (shared range, ∞ in a top band labelled "identical"),
/// each point coloured by its setting and labelled with the setting's short name; a key above the grid gives
/// each short name's full setting (`settings`: (short, full) pairs, indexed by `TradeoffPoint::setting`).
pub fn tradeoff_plot(
    path: &Path,
    title: &str,
    panels: &[TradeoffPanel],
    settings: &[(String, String)],
    cols: usize,
    (panel_w, panel_h): (u32, u32),
) -> Result<(), String> {
    let rows = panels.len().div_ceil(cols).max(1);
    let key_h = 40 + 26 * settings.len().div_ceil(5) as u32;
    let (width, height) = (panel_w * cols as u32, key_h + panel_h * rows as u32);
    let mut buf = vec![255u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (key, grid) = root.split_vertically(key_h);
        draw_key(&key, title, settings)?;
        for (area, panel) in grid.split_evenly((rows, cols)).iter().zip(panels) {
            draw_panel(area, panel)?;
        }
        root.present().map_err(err)?;
    }
    write_png(path, &buf, width, height)
}

/// The title and the key of setting colours and short names above the trade-off grid.
fn draw_key(
    area: &DrawingArea<BitMapBackend, Shift>,
    title: &str,
    settings: &[(String, String)],
) -> Result<(), String> {
    let (w, _) = area.dim_in_pixel();
    let title_font = ("sans-serif", 26).into_font().style(FontStyle::Bold);
    let tw = area.estimate_text_size(title, &TextStyle::from(title_font.clone())).map_err(err)?.0 as i32;
    area.draw(&Text::new(title, (w as i32 / 2 - tw / 2, 8), title_font)).map_err(err)?;
    let font = ("sans-serif", 18).into_font();
    let per_row = 5;
    let col_w = w as i32 / per_row as i32;
    for (i, (short, full)) in settings.iter().enumerate() {
        let x = 20 + col_w * (i % per_row) as i32;
        let y = 50 + 26 * (i / per_row) as i32;
        let color = PALETTE[i % PALETTE.len()];
        area.draw(&Circle::new((x, y), 6, color.filled())).map_err(err)?;
        area.draw(&Text::new(format!("{short} = {full}"), (x + 12, y - 10), font.clone())).map_err(err)?;
    }
    Ok(())
}

/// A pixel rectangle (left, top, right, bottom).
type Rect = (i32, i32, i32, i32);

fn overlaps(a: Rect, b: Rect) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// One scene's panel: its points, each labelled where the label overlaps no other label or marker if it can.
fn draw_panel(area: &DrawingArea<BitMapBackend, Shift>, panel: &TradeoffPanel) -> Result<(), String> {
    // Room on the right for the slowest point's label.
    let (xlo, xhi) = log_range(panel.points.iter().map(|p| p.ms), 1.5).map_or((1.0, 1000.0), |(lo, hi)| (lo, hi * 1.5));
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!("{} (PSNR vs {})", panel.scene, panel.against),
            ("sans-serif", 19).into_font().style(FontStyle::Bold),
        )
        .margin(10)
        .margin_right(16)
        .x_label_area_size(38)
        .y_label_area_size(48)
        .build_cartesian_2d((xlo..xhi).log_scale().with_key_points(ticks_125(xlo, xhi)), PSNR_LO..PSNR_TOP)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("ms per frame (log)")
        .y_desc("PSNR dB")
        .x_label_formatter(&|v| ms_label(*v))
        .y_labels(8)
        .y_label_formatter(&|v| if *v > PSNR_HI { String::new() } else { format!("{v:.0}") })
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 15))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(err)?;
    // The "identical" band.
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(xlo, PSNR_HI + 2.0), (xhi, PSNR_TOP)],
            RGBColor(235, 235, 235).filled(),
        )))
        .map_err(err)?;
    let band_font = ("sans-serif", 13).into_font();
    let band_at = chart.backend_coord(&(xlo * 1.05, PSNR_TOP - 1.0));
    let band_size = area.estimate_text_size("identical (∞)", &TextStyle::from(band_font.clone())).map_err(err)?;
    chart
        .draw_series(std::iter::once(Text::new(
            "identical (∞)",
            (xlo * 1.05, PSNR_TOP - 1.0),
            band_font.color(&RGBColor(90, 90, 90)),
        )))
        .map_err(err)?;
    let y_of = |p: f64| if p.is_infinite() { PSNR_INF } else { p.clamp(PSNR_LO, PSNR_HI) };
    let pts: Vec<&TradeoffPoint> = panel.points.iter().filter(|p| p.ms.is_finite() && !p.psnr.is_nan()).collect();
    // Markers first; their boxes are obstacles for the labels.
    let pix: Vec<(i32, i32)> = pts.iter().map(|p| chart.backend_coord(&(p.ms, y_of(p.psnr)))).collect();
    let mut taken: Vec<Rect> = pix.iter().map(|&(x, y)| (x - 5, y - 5, x + 5, y + 5)).collect();
    taken.push((band_at.0, band_at.1, band_at.0 + band_size.0 as i32, band_at.1 + band_size.1 as i32));
    chart
        .draw_series(
            pts.iter().map(|p| Circle::new((p.ms, y_of(p.psnr)), 5, PALETTE[p.setting % PALETTE.len()].filled())),
        )
        .map_err(err)?;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let font = ("sans-serif", 14).into_font();
    // Label the points from the top down so that crowded rows (the ∞ band) fill in order.
    let mut order: Vec<usize> = (0..pts.len()).collect();
    order.sort_by_key(|&i| (pix[i].1, pix[i].0));
    for i in order {
        let (px, py) = pix[i];
        let label = &pts[i].label;
        let (tw, th) = area.estimate_text_size(label, &TextStyle::from(font.clone())).map_err(err)?;
        let (tw, th) = (tw as i32, th as i32);
        // Candidate top-left corners: right, left, above, below, then diagonals and further out.
        let mut cands = Vec::new();
        for d in 0..6 {
            let s = d * (th + 1);
            cands.extend([
                (px + 8, py - th / 2 - s),
                (px + 8, py - th / 2 + s),
                (px - 8 - tw, py - th / 2 - s),
                (px - 8 - tw, py - th / 2 + s),
                (px - tw / 2, py - 8 - th - s),
                (px - tw / 2, py + 8 + s),
            ]);
        }
        let inside = |r: Rect| r.0 >= xr.start && r.2 <= xr.end && r.1 >= yr.start && r.3 <= yr.end;
        let rect = |(x, y): (i32, i32)| (x, y, x + tw, y + th);
        let best = cands
            .iter()
            .map(|&c| rect(c))
            .find(|&r| inside(r) && !taken.iter().any(|&t| overlaps(r, t)))
            .or_else(|| cands.iter().map(|&c| rect(c)).find(|&r| inside(r)))
            .unwrap_or(rect(cands[0]));
        taken.push(best);
        let color = PALETTE[pts[i].setting % PALETTE.len()];
        // A leader line when the label sits away from its point.
        let (cx, cy) = ((best.0 + best.2) / 2, (best.1 + best.3) / 2);
        if (cx - px).abs() > tw / 2 + 12 || (cy - py).abs() > th + 6 {
            let ex = cx.clamp(best.0, best.2);
            let ey = if cy > py { best.1 } else { best.3 };
            area.draw(&PathElement::new(
                vec![(px - area_x(area), py - area_y(area)), (ex - area_x(area), ey - area_y(area))],
                color.mix(0.6),
            ))
            .map_err(err)?;
        }
        area.draw(&Text::new(
            label.as_str(),
            (best.0 - area_x(area), best.1 - area_y(area)),
            font.clone().color(&color.mix(1.0)),
        ))
        .map_err(err)?;
    }
    Ok(())
}

/// The area's left edge in the backend's pixels (backend_coord and get_pixel_range are absolute; drawing on an
/// area is relative to it).
fn area_x(area: &DrawingArea<BitMapBackend, Shift>) -> i32 {
    area.get_base_pixel().0
}

fn area_y(area: &DrawingArea<BitMapBackend, Shift>) -> i32 {
    area.get_base_pixel().1
}

/// Writes an RGB buffer as an 8-bit PNG.
fn write_png(path: &Path, rgb: &[u8], width: u32, height: u32) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::Best);
    let mut w = enc.write_header().map_err(|e| format!("{}: {e}", path.display()))?;
    w.write_image_data(rgb).map_err(|e| format!("{}: {e}", path.display()))
}
