/// A decoded RGB image.
struct Image {
    width: u32,
    height: u32,
    rgb: Vec<u8>,
}

/// Decode an 8-bit RGB PNG with the `png` crate.
fn decode_png(bytes: &[u8]) -> Result<Image, String> {
    let mut reader = png::Decoder::new(bytes)
        .read_info()
        .map_err(|e| e.to_string())?;
    let mut rgb = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut rgb).map_err(|e| e.to_string())?;
    if info.color_type != png::ColorType::Rgb {
        return Err(format!("colour type {:?}", info.color_type));
    }
    rgb.truncate(info.buffer_size());
    Ok(Image {
        width: info.width,
        height: info.height,
        rgb,
    })
}
use super::Figure as _;
use super::style::{MARKER_SHAPES, PALETTE, marker_vertices};
use super::*;

/// Pixels darker than this (0–255 grey) count as ink: text is drawn black, grid lines at
/// 12 % opacity (about 224 grey) stay above it.
const INK_MAX_GREY: u8 = 100;

/// A title of 14 glyphs at 22 px covers hundreds of ink pixels; fewer means no text was drawn.
const MIN_TITLE_INK_PIXELS: usize = 200;

fn sine_chart() -> Chart {
    let t: Vec<f64> = (0..200).map(|i| i as f64 * 0.05).collect();
    Chart::new("Heave response", "time t [s]", "heave z [m]")
        .line("simulated", t.iter().map(|&x| (x, x.sin() * 0.1)))
        .dashed("linear theory", t.iter().map(|&x| (x, x.sin() * 0.09)))
        .markers(
            "measured",
            t.iter().step_by(10).map(|&x| (x, x.sin() * 0.11)),
        )
        .line_markers("fitted", t.iter().step_by(15).map(|&x| (x, x.cos() * 0.05)))
}

/// Text content of every `<text>` element, trimmed.
fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_owned())
        })
        .collect()
}

fn ink_pixels(
    rgb: &[u8],
    width: u32,
    cols: std::ops::Range<u32>,
    rows: std::ops::Range<u32>,
) -> usize {
    rows.flat_map(|r| cols.clone().map(move |c| (r, c)))
        .filter(|&(r, c)| {
            let i = 3 * (r * width + c) as usize;
            rgb[i..i + 3].iter().all(|&v| v <= INK_MAX_GREY)
        })
        .count()
}

#[test]
fn svg_contains_title_axis_labels_and_every_series_label() {
    let svg = sine_chart().to_svg_string().unwrap();
    assert!(svg.starts_with("<svg"));
    assert!(svg.trim_end().ends_with("</svg>"));
    let texts = svg_texts(&svg);
    for label in [
        "Heave response",
        "time t [s]",
        "heave z [m]",
        "simulated",
        "linear theory",
        "measured",
        "fitted",
    ] {
        assert!(
            texts.iter().any(|t| t == label),
            "missing {label:?} in {texts:?}"
        );
    }
    assert!(!texts.iter().any(|t| t == "no data"));
    assert!(svg.contains(r#"font-family="DejaVu Sans, sans-serif""#));
}

#[test]
fn svg_escapes_markup_in_labels() {
    let svg = Chart::new("F < 2 & m", "x", "y")
        .line("a", [(0.0, 0.0), (1.0, 1.0)])
        .to_svg_string()
        .unwrap();
    assert!(svg.contains("F &lt; 2 &amp; m"));
    assert!(!svg.contains("F < 2"));
}

#[test]
fn fixed_range_gives_the_expected_tick_labels() {
    let svg = Chart::new("t", "x", "y")
        .line("a", [(0.3, 0.3), (0.6, 0.7)])
        .with_x_range(0.0, 1.0)
        .with_y_range(0.0, 1.0)
        .to_svg_string()
        .unwrap();
    let texts = svg_texts(&svg);
    for tick in ["0", "0.2", "0.4", "0.6", "0.8", "1"] {
        assert!(
            texts.iter().any(|t| t == tick),
            "missing tick {tick} in {texts:?}"
        );
    }
}

#[test]
fn png_has_signature_and_decodes_to_requested_size() {
    let chart = sine_chart().with_size(640, 400);
    let png = chart.to_png_bytes().unwrap();
    assert_eq!(&png[..8], &[0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A]);
    let img = decode_png(&png).unwrap();
    assert_eq!((img.width, img.height), (640, 400));
    assert_eq!(img.rgb.len(), 640 * 400 * 3);
    assert_eq!(
        img.rgb,
        chart.to_rgb().unwrap(),
        "PNG holds exactly the rendered pixels"
    );
}

#[test]
fn png_contains_text_rendered_with_the_shipped_font() {
    let with_title = Chart::new("Heave response", "", "").line("", [(0.0, 0.0), (1.0, 1.0)]);
    let without = Chart::new("", "", "").line("", [(0.0, 0.0), (1.0, 1.0)]);
    // The caption band: centre columns, top rows; the diagonal data line lies elsewhere.
    let band = |c: &Chart| ink_pixels(&c.to_rgb().unwrap(), 800, 300..500, 0..40);
    assert!(
        band(&with_title) >= MIN_TITLE_INK_PIXELS,
        "{}",
        band(&with_title)
    );
    assert_eq!(band(&without), 0);
}

#[test]
fn series_use_distinct_palette_colours() {
    let levels = [0.0, 1.0, 2.0];
    let mut chart = Chart::new("levels", "x", "y");
    for (i, &y) in levels.iter().enumerate() {
        chart = chart.line(format!("s{i}"), [(0.0, y), (10.0, y)]);
    }
    let rgb = chart.to_rgb().unwrap();
    for colour in &PALETTE[..levels.len()] {
        let found = rgb
            .chunks_exact(3)
            .any(|p| p == [colour.0, colour.1, colour.2]);
        assert!(found, "no pixel of {colour:?}");
    }
    let distinct: std::collections::HashSet<_> = PALETTE.iter().map(|c| (c.0, c.1, c.2)).collect();
    assert_eq!(distinct.len(), PALETTE.len());
}

#[test]
fn marker_shapes_are_distinct() {
    const RADIUS_PX: f64 = 5.0;
    let shapes: Vec<_> = (0..MARKER_SHAPES)
        .map(|s| marker_vertices(s, RADIUS_PX))
        .collect();
    for i in 0..shapes.len() {
        assert!(shapes[i].len() >= 3, "shape {i} is not a polygon");
        for j in 0..i {
            assert_ne!(shapes[i], shapes[j], "shapes {i} and {j} coincide");
        }
    }
}

#[test]
fn non_finite_points_are_skipped_without_panic() {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let chart = Chart::new("gaps", "x", "y")
        .line(
            "line",
            [(0.0, 0.0), (1.0, nan), (2.0, 1.0), (inf, 2.0), (3.0, 0.5)],
        )
        .markers("pts", [(nan, nan), (1.0, -inf), (1.5, 0.5)])
        .dashed("all bad", [(nan, 1.0), (inf, -inf)])
        .line_markers("lm", [(-inf, 0.0), (0.5, 0.5)]);
    let svg = chart.to_svg_string().unwrap();
    assert!(!svg.contains("NaN") && !svg.contains("inf"));
    assert!(!svg_texts(&svg).iter().any(|t| t == "no data"));
    chart.to_png_bytes().unwrap();
}

#[test]
fn empty_charts_render_no_data() {
    let nan = f64::NAN;
    let charts = [
        Chart::new("nothing", "x", "y"),
        Chart::new("empty series", "x", "y").line("a", []),
        Chart::new("all non-finite", "x", "y").markers("a", [(nan, 1.0), (1.0, f64::INFINITY)]),
        Chart::new("fixed range", "x", "y")
            .with_x_range(-5.0, 5.0)
            .line("a", []),
    ];
    for chart in &charts {
        let texts = svg_texts(&chart.to_svg_string().unwrap());
        assert!(
            texts.iter().any(|t| t == "no data"),
            "{}: {texts:?}",
            chart.title
        );
        assert!(texts.iter().any(|t| t == &chart.title));
        decode_png(&chart.to_png_bytes().unwrap()).unwrap();
    }
}

#[test]
fn degenerate_ranges_are_widened() {
    // All x equal (a vertical line) and a single point: both axes degenerate.
    let vertical = Chart::new("vertical", "x", "y").line("a", [(2.0, 0.0), (2.0, 1.0)]);
    let texts = svg_texts(&vertical.to_svg_string().unwrap());
    assert!(
        texts.iter().any(|t| t == "2"),
        "x ticks around 2: {texts:?}"
    );
    let single = Chart::new("single", "x", "y").markers("a", [(0.0, 0.0)]);
    let texts = svg_texts(&single.to_svg_string().unwrap());
    assert!(texts.iter().any(|t| t == "0"), "{texts:?}");
    let fixed_equal = Chart::new("eq", "x", "y")
        .with_y_range(3.0, 3.0)
        .line("a", [(0.0, 3.0)]);
    decode_png(&fixed_equal.to_png_bytes().unwrap()).unwrap();
}

#[test]
fn extreme_magnitudes_render_or_fail_cleanly() {
    let tiny = Chart::new("tiny", "x", "y").line("a", [(0.0, 1e-12), (1.0, 3e-12)]);
    let texts = svg_texts(&tiny.to_svg_string().unwrap());
    assert!(texts.iter().any(|t| t.contains("e-12")), "{texts:?}");
    let subnormal = Chart::new("sub", "x", "y").line("a", [(0.0, 5e-324), (1.0, 1e-323)]);
    assert!(subnormal.to_svg_string().is_ok());
    let huge = Chart::new("huge", "x", "y").line("a", [(0.0, -1e308), (1.0, 1e308)]);
    assert!(matches!(huge.to_svg_string(), Err(PlotError::Draw(_))));
    assert!(matches!(huge.to_png_bytes(), Err(PlotError::Draw(_))));
}

#[test]
fn invalid_parameters_are_reported_by_field() {
    let field_of = |r: Result<String, PlotError>| match r {
        Err(PlotError::InvalidParameter { field, .. }) => field,
        other => panic!("expected InvalidParameter, got {other:?}"),
    };
    let c = || Chart::new("t", "x", "y").line("a", [(0.0, 0.0)]);
    assert_eq!(field_of(c().with_size(0, 500).to_svg_string()), "width_px");
    assert_eq!(
        field_of(c().with_size(800, MAX_SIDE_PX + 1).to_svg_string()),
        "height_px"
    );
    assert_eq!(
        field_of(c().with_x_range(1.0, 0.0).to_svg_string()),
        "x_range"
    );
    assert_eq!(
        field_of(c().with_y_range(f64::NAN, 1.0).to_svg_string()),
        "y_range"
    );
    assert_eq!(
        field_of(c().with_y_range(-f64::MAX, f64::MAX).to_svg_string()),
        "y_range"
    );
    assert_eq!(
        field_of(Panel::new(vec![c()], 0).to_svg_string()),
        "columns"
    );
    let bad_child = Panel::new(vec![c().with_x_range(2.0, 1.0)], 1);
    assert_eq!(field_of(bad_child.to_svg_string()), "x_range");
}

#[test]
fn panel_renders_four_charts() {
    let titles = ["heave", "pitch", "CG acceleration", "bow acceleration"];
    let charts: Vec<Chart> = titles
        .iter()
        .map(|t| Chart::new(*t, "time t [s]", "value").line("sim", [(0.0, 1.0), (1.0, 2.0)]))
        .collect();
    let panel = Panel::new(charts, 2).with_title("Run 7");
    assert_eq!(
        (panel.width_px, panel.height_px),
        (2 * Panel::DEFAULT_CELL_PX.0, 2 * Panel::DEFAULT_CELL_PX.1)
    );
    let svg = panel.to_svg_string().unwrap();
    assert!(svg.starts_with("<svg"));
    let texts = svg_texts(&svg);
    for t in titles.iter().chain(&["Run 7"]) {
        assert!(texts.iter().any(|x| x == t), "missing {t:?}");
    }
    let img = decode_png(&panel.to_png_bytes().unwrap()).unwrap();
    assert_eq!((img.width, img.height), (panel.width_px, panel.height_px));
    // an odd count leaves an empty cell; an empty panel says so
    Panel::new(vec![sine_chart(); 3], 2).to_png_bytes().unwrap();
    let texts = svg_texts(&Panel::new(vec![], 2).to_svg_string().unwrap());
    assert!(texts.iter().any(|t| t == "no data"));
}

#[test]
fn writes_are_atomic_and_leave_only_the_targets() {
    let dir = tempfile::tempdir().unwrap();
    let stem = dir.path().join("run.v2");
    sine_chart().write_svg_and_png(&stem).unwrap();
    Panel::new(vec![sine_chart(); 4], 2)
        .write_svg_and_png(&dir.path().join("panel"))
        .unwrap();
    let mut names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["panel.png", "panel.svg", "run.v2.png", "run.v2.svg"]
    );
    let svg = std::fs::read_to_string(dir.path().join("run.v2.svg")).unwrap();
    assert!(svg.starts_with("<svg"));
    let png = std::fs::read(dir.path().join("run.v2.png")).unwrap();
    let img = decode_png(&png).unwrap();
    assert_eq!((img.width, img.height), Chart::DEFAULT_SIZE_PX);
}

#[test]
fn write_failure_names_the_path() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("missing").join("plot.png");
    match sine_chart().write_png(&path) {
        Err(PlotError::Io { path: p, .. }) => assert_eq!(p, path),
        other => panic!("expected Io error, got {other:?}"),
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

/// Mostly ordinary values, with NaN, infinities, subnormals and extremes mixed in.
fn any_f64() -> impl proptest::strategy::Strategy<Value = f64> {
    use proptest::prelude::*;
    prop_oneof![
        4 => -1e3..1e3f64,
        1 => proptest::num::f64::ANY,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::MIN_POSITIVE * f64::EPSILON),
    ]
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]
    /// Arbitrary points never make rendering panic: it either succeeds or returns an error.
    #[test]
    fn arbitrary_points_never_panic(
        points in proptest::collection::vec((any_f64(), any_f64()), 0..40),
        style in 0usize..4,
    ) {
        let style = [SeriesStyle::Line, SeriesStyle::Markers, SeriesStyle::LineMarkers, SeriesStyle::Dashed][style];
        let chart = Chart::new("p", "x", "y")
            .with_size(300, 200)
            .with_series(Series::new("s", points, style));
        let _ = chart.to_svg_string();
        let _ = chart.to_rgb();
    }
}
