//! Every figure of `screwkin reproduce`, rendered into a temporary folder: each file exists,
//! decodes, has the expected size, and has drawn text; the animations have the expected
//! number of frames.

use image::AnimationDecoder;
use screwkin_experiments::figures::{write_all, FRAME_SIZE, LEG_FIGURE_SIZE};
use screwkin_experiments::scenes::WALK_FRAMES_PER_SEGMENT;
use std::path::Path;

/// Pixels that differ from the white background inside a box, as a fraction.
fn ink(img: &image::RgbImage, x0: u32, y0: u32, x1: u32, y1: u32) -> f64 {
    let mut n = 0usize;
    for y in y0..y1 {
        for x in x0..x1 {
            if img.get_pixel(x, y).0 != [255, 255, 255] {
                n += 1;
            }
        }
    }
    n as f64 / ((x1 - x0) * (y1 - y0)) as f64
}

fn gif_frames(path: &Path) -> usize {
    let file = std::fs::File::open(path).unwrap();
    let decoder = image::codecs::gif::GifDecoder::new(std::io::BufReader::new(file)).unwrap();
    decoder.into_frames().count()
}

#[test]
fn every_figure_is_written_and_readable() {
    let dir = tempfile::tempdir().unwrap();
    let files = write_all(dir.path(), &screwkin_experiments::scenes::all().unwrap()).unwrap();
    let stems: Vec<String> = [
        "4_1_1", "4_1_2", "4_1_3", "4_1_4", "4_2_1", "4_2_2", "4_2_3", "4_2_4", "4_2_5", "4_2_6",
        "4_3",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain((1..=8).map(|i| format!("step_h{i}")))
    .collect();
    for stem in &stems {
        for ext in ["png", "svg"] {
            let p = dir.path().join(format!("{stem}.{ext}"));
            assert!(files.contains(&p), "{} not written", p.display());
        }
        let png = image::open(dir.path().join(format!("{stem}.png")))
            .unwrap()
            .to_rgb8();
        assert_eq!(png.dimensions(), LEG_FIGURE_SIZE, "{stem}");
        // The title, top left, is drawn text: some pixels differ from the background, most do not.
        let title = ink(&png, 10, 8, 500, 50);
        assert!(title > 0.02 && title < 0.6, "{stem}: title box ink {title}");
        // A panel caption ("projection on Y-Z ...") over the right panel.
        let (w, _) = LEG_FIGURE_SIZE;
        let caption = ink(&png, w * 70 / 100, 62, w * 95 / 100, 86);
        assert!(caption > 0.01, "{stem}: caption ink {caption}");
        let svg = std::fs::read_to_string(dir.path().join(format!("{stem}.svg"))).unwrap();
        assert!(
            svg.contains("<text") && svg.contains("projection on X-Z"),
            "{stem}: svg text"
        );
        assert!(
            svg.contains("initial links") && svg.contains("final joints"),
            "{stem}: legend"
        );
    }
    let conv = image::open(dir.path().join("convergence.png"))
        .unwrap()
        .to_rgb8();
    assert_eq!(conv.dimensions(), FRAME_SIZE);
    assert!(ink(&conv, 150, 5, 750, 40) > 0.02, "convergence title");
    assert_eq!(
        gif_frames(&dir.path().join("walk.gif")),
        8 * WALK_FRAMES_PER_SEGMENT + 1
    );
    // Both legs walking: the default gait's frames (4 steps of 20, and the last), drawn
    // with ink in both views.
    let biped = dir.path().join("biped_walk.gif");
    assert_eq!(gif_frames(&biped), 4 * 20 + 1);
    let first = image::open(&biped).unwrap().to_rgb8();
    let (w, h) = first.dimensions();
    assert!(
        ink(&first, 10, 60, w * 35 / 100 - 10, h - 60) > 0.01,
        "front view"
    );
    assert!(
        ink(&first, w * 36 / 100, 60, w * 64 / 100 - 10, h - 60) > 0.01,
        "side view"
    );
    // The 4.2.6 fix-point converges in 16 passes: the start plus one frame per pass.
    assert_eq!(
        gif_frames(&dir.path().join("fixpoint_4_2_4_target.gif")),
        17
    );
}
