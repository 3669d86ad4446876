//! A small hand-written SVG writer: panels with data coordinates, axes, run-length rasters.
use std::fmt::Write as _;

/// An SVG document being written.
pub struct Svg {
    width: f64,
    height: f64,
    body: String,
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Svg {
    /// An empty white canvas of `width × height` pixels.
    pub fn new(width: f64, height: f64) -> Self {
        let mut s = Svg {
            width,
            height,
            body: String::new(),
        };
        s.rect(0.0, 0.0, width, height, "#ffffff", None);
        s
    }

    /// The finished document.
    pub fn finish(self) -> String {
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
             font-family=\"Helvetica, Arial, sans-serif\">\n{}</svg>\n",
            self.body,
            w = self.width,
            h = self.height
        )
    }

    /// A filled rectangle (optional opacity).
    pub fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, fill: &str, opacity: Option<f64>) {
        let op = opacity
            .map(|o| format!(" fill-opacity=\"{o:.3}\""))
            .unwrap_or_default();
        let _ = writeln!(
            self.body,
            "<rect x=\"{x:.2}\" y=\"{y:.2}\" width=\"{w:.2}\" height=\"{h:.2}\" fill=\"{fill}\"{op}/>"
        );
    }

    /// An unfilled rectangle.
    pub fn frame(&mut self, x: f64, y: f64, w: f64, h: f64, stroke: &str) {
        let _ = writeln!(
            self.body,
            "<rect x=\"{x:.2}\" y=\"{y:.2}\" width=\"{w:.2}\" height=\"{h:.2}\" fill=\"none\" stroke=\"{stroke}\"/>"
        );
    }

    /// A line segment.
    pub fn line(&mut self, x1: f64, y1: f64, x2: f64, y2: f64, stroke: &str, width: f64) {
        let _ = writeln!(
            self.body,
            "<line x1=\"{x1:.2}\" y1=\"{y1:.2}\" x2=\"{x2:.2}\" y2=\"{y2:.2}\" stroke=\"{stroke}\" stroke-width=\"{width}\"/>"
        );
    }

    /// A polyline through pixel points.
    pub fn polyline(&mut self, pts: &[(f64, f64)], stroke: &str, width: f64) {
        let mut d = String::new();
        for (x, y) in pts {
            let _ = write!(d, "{x:.2},{y:.2} ");
        }
        let _ = writeln!(
            self.body,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{stroke}\" stroke-width=\"{width}\" stroke-linejoin=\"round\"/>",
            d.trim_end()
        );
    }

    /// A filled polygon.
    pub fn polygon(&mut self, pts: &[(f64, f64)], fill: &str, opacity: f64) {
        let mut d = String::new();
        for (x, y) in pts {
            let _ = write!(d, "{x:.2},{y:.2} ");
        }
        let _ = writeln!(
            self.body,
            "<polygon points=\"{}\" fill=\"{fill}\" fill-opacity=\"{opacity:.3}\" stroke=\"none\"/>",
            d.trim_end()
        );
    }

    /// A filled circle.
    pub fn circle(&mut self, x: f64, y: f64, r: f64, fill: &str) {
        let _ = writeln!(
            self.body,
            "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"{r:.2}\" fill=\"{fill}\"/>"
        );
    }

    /// An ellipse with semi-axes (rx, ry) rotated by `deg` degrees (clockwise on screen).
    #[allow(clippy::too_many_arguments)]
    pub fn ellipse(
        &mut self,
        x: f64,
        y: f64,
        rx: f64,
        ry: f64,
        deg: f64,
        stroke: &str,
        width: f64,
    ) {
        let _ = writeln!(
            self.body,
            "<ellipse cx=\"{x:.2}\" cy=\"{y:.2}\" rx=\"{rx:.2}\" ry=\"{ry:.2}\" transform=\"rotate({deg:.2} {x:.2} {y:.2})\" \
             fill=\"none\" stroke=\"{stroke}\" stroke-width=\"{width}\"/>"
        );
    }

    /// Text; `anchor` is start, middle or end.
    pub fn text(&mut self, x: f64, y: f64, size: f64, anchor: &str, s: &str) {
        let _ = writeln!(
            self.body,
            "<text x=\"{x:.2}\" y=\"{y:.2}\" font-size=\"{size}\" text-anchor=\"{anchor}\">{}</text>",
            esc(s)
        );
    }

    /// Text rotated by −90° (a vertical axis label).
    pub fn vtext(&mut self, x: f64, y: f64, size: f64, s: &str) {
        let _ = writeln!(
            self.body,
            "<text x=\"{x:.2}\" y=\"{y:.2}\" font-size=\"{size}\" text-anchor=\"middle\" transform=\"rotate(-90 {x:.2} {y:.2})\">{}</text>",
            esc(s)
        );
    }
}

/// A plotting area: data box → pixel box (y up).
#[derive(Clone, Copy, Debug)]
pub struct Panel {
    /// Pixel left, top, width, height.
    pub px: (f64, f64, f64, f64),
    /// Data x range.
    pub xr: (f64, f64),
    /// Data y range.
    pub yr: (f64, f64),
}

impl Panel {
    /// Data → pixel.
    pub fn map(&self, x: f64, y: f64) -> (f64, f64) {
        let (l, t, w, h) = self.px;
        (
            l + (x - self.xr.0) / (self.xr.1 - self.xr.0) * w,
            t + h - (y - self.yr.0) / (self.yr.1 - self.yr.0) * h,
        )
    }

    /// Pixels per data unit along x and y.
    pub fn scale(&self) -> (f64, f64) {
        (
            self.px.2 / (self.xr.1 - self.xr.0),
            self.px.3 / (self.yr.1 - self.yr.0),
        )
    }

    /// Frame, ticks and tick labels, optional axis labels and title.
    pub fn axes(&self, svg: &mut Svg, xlabel: &str, ylabel: &str, title: &str) {
        let (l, t, w, h) = self.px;
        svg.frame(l, t, w, h, "#333333");
        for v in ticks(self.xr.0, self.xr.1) {
            let (x, _) = self.map(v, self.yr.0);
            svg.line(x, t + h, x, t + h + 4.0, "#333333", 1.0);
            svg.text(x, t + h + 15.0, 10.0, "middle", &fmt_tick(v));
        }
        for v in ticks(self.yr.0, self.yr.1) {
            let (_, y) = self.map(self.xr.0, v);
            svg.line(l - 4.0, y, l, y, "#333333", 1.0);
            svg.text(l - 6.0, y + 3.5, 10.0, "end", &fmt_tick(v));
        }
        if !xlabel.is_empty() {
            svg.text(l + w / 2.0, t + h + 30.0, 11.0, "middle", xlabel);
        }
        if !ylabel.is_empty() {
            svg.vtext(l - 34.0, t + h / 2.0, 11.0, ylabel);
        }
        if !title.is_empty() {
            svg.text(l + w / 2.0, t - 6.0, 12.0, "middle", title);
        }
    }

    /// Draws a `nx × ny` grid of cells (row-major, row 0 at the data's low y)
    /// coloured by `colour(value)` (`None` = transparent), merging runs of
    /// equal colour along rows so that the file stays small.
    pub fn raster(
        &self,
        svg: &mut Svg,
        nx: usize,
        ny: usize,
        values: &[f64],
        colour: impl Fn(f64) -> Option<String>,
    ) {
        let (l, t, w, h) = self.px;
        let cw = w / nx as f64;
        let ch = h / ny as f64;
        for j in 0..ny {
            let mut i = 0;
            while i < nx {
                let c = colour(values[j * nx + i]);
                let mut k = i + 1;
                while k < nx && colour(values[j * nx + k]) == c {
                    k += 1;
                }
                if let Some(col) = c {
                    // Slight overlap hides hairline seams between cells.
                    let y = t + h - (j + 1) as f64 * ch;
                    svg.rect(
                        l + i as f64 * cw,
                        y,
                        (k - i) as f64 * cw + 0.3,
                        ch + 0.3,
                        &col,
                        None,
                    );
                }
                i = k;
            }
        }
    }
}

/// About 5 "nice" tick values covering [lo, hi].
pub fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    if !(span > 0.0 && span.is_finite()) {
        return vec![lo];
    }
    let raw = span / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| span / s <= 6.0)
        .unwrap_or(10.0 * mag);
    let mut v = (lo / step).ceil() * step;
    let mut out = Vec::new();
    while v <= hi + step * 1e-9 {
        out.push(if v.abs() < step * 1e-9 { 0.0 } else { v });
        v += step;
    }
    out
}

fn fmt_tick(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// A perceptual-ish sequential colour map (dark blue → yellow), t ∈ [0, 1].
pub fn heat(t: f64) -> String {
    let t = t.clamp(0.0, 1.0);
    let stops = [
        (0.0, (0x0d, 0x08, 0x87)),
        (0.25, (0x7e, 0x03, 0xa8)),
        (0.5, (0xcc, 0x47, 0x78)),
        (0.75, (0xf8, 0x95, 0x40)),
        (1.0, (0xf0, 0xf9, 0x21)),
    ];
    let mut k = 0;
    while k + 2 < stops.len() && t > stops[k + 1].0 {
        k += 1;
    }
    let (t0, a) = stops[k];
    let (t1, b) = stops[k + 1];
    let f = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
    let mix = |x: u8, y: u8| (f64::from(x) + f * (f64::from(y) - f64::from(x))).round() as u8;
    format!(
        "#{:02x}{:02x}{:02x}",
        mix(a.0, b.0),
        mix(a.1, b.1),
        mix(a.2, b.2)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_ticks() {
        assert_eq!(
            ticks(0.0, 500.0),
            vec![0.0, 100.0, 200.0, 300.0, 400.0, 500.0]
        );
        assert_eq!(ticks(-1.0, 1.0), vec![-1.0, -0.5, 0.0, 0.5, 1.0]);
        assert_eq!(fmt_tick(0.25), "0.25");
        assert_eq!(heat(0.0), "#0d0887");
        assert_eq!(heat(1.0), "#f0f921");
    }

    #[test]
    fn raster_merges_runs() {
        let mut s = Svg::new(100.0, 100.0);
        let p = Panel {
            px: (0.0, 0.0, 100.0, 100.0),
            xr: (0.0, 1.0),
            yr: (0.0, 1.0),
        };
        p.raster(&mut s, 4, 1, &[1.0, 1.0, 0.0, 1.0], |v| {
            (v > 0.5).then(|| "#000".to_string())
        });
        let doc = s.finish();
        assert_eq!(doc.matches("fill=\"#000\"").count(), 2);
    }
}
