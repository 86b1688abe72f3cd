//! The README's promises that a test can check: its quick start is `examples/quickstart.rs`
//! exactly (so that the copy a reader sees is the program CI runs), and every relative link
//! in it names a file of the checkout.

use std::path::Path;

fn readme() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap()
}

#[test]
fn the_quick_start_is_the_example() {
    let text = readme();
    let begin = "<!-- quickstart:begin -->\n```rust\n";
    let end = "```\n<!-- quickstart:end -->";
    let start = text.find(begin).expect("the quick start's opening marker") + begin.len();
    let stop = text[start..].find(end).expect("the closing marker") + start;
    let example = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/quickstart.rs"),
    )
    .unwrap();
    assert_eq!(&text[start..stop], example);
    // A short program (issue 37 asks for about ten lines): the body of main, comments aside.
    let body = example
        .lines()
        .skip_while(|l| !l.starts_with("fn main"))
        .filter(|l| !l.trim_start().starts_with("//"))
        .count();
    assert!(body <= 20, "{body} lines");
}

#[test]
fn every_relative_link_resolves() {
    let text = readme();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut checked = 0;
    for piece in text.split("](").skip(1) {
        let target = &piece[..piece.find(')').unwrap()];
        if target.starts_with("http") || target.starts_with('#') {
            continue;
        }
        let file = target.split('#').next().unwrap();
        assert!(
            root.join(file).exists(),
            "README links to {target}, which is missing"
        );
        checked += 1;
    }
    assert!(checked >= 10, "only {checked} links");
}

/// The README's real-robot table is the summary of the committed report, exactly (the
/// report writes it; the README copies it, and this keeps the copy honest).
#[test]
fn the_real_robot_table_is_the_reports() {
    let text = readme();
    let begin = "<!-- ik_real_robots summary -->\n";
    let start = text.find(begin).expect("the table's opening marker") + begin.len();
    let stop = text[start..]
        .find("<!-- end -->")
        .expect("the closing marker")
        + start;
    let report = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/out/ik_real_robots.md"),
    )
    .unwrap();
    let from = report.find("## Summary\n\n").expect("the report's summary") + 12;
    let to = report[from..].find("\n\n").expect("the summary's end") + from + 1;
    assert_eq!(&text[start..stop], &report[from..to]);
    assert!(text[start..stop].lines().count() >= 8);
}
