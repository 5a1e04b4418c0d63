//! The paper's fixtures exist twice: `crates/pipedyn/fixtures/` is the
//! source (embedded by `pipedyn::paper` and `pipedyn::case`, inside the
//! crate so that it can be published), the workspace's `fixtures/` the copy
//! the design card names. They must be byte-identical.

use std::fs;
use std::path::Path;

#[test]
fn top_level_fixtures_are_byte_identical_copies_of_the_crates() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let source = root.join("crates/pipedyn/fixtures");
    let copy = root.join("fixtures");
    let names = |dir: &Path| {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    let files = names(&source);
    assert_eq!(
        files,
        names(&copy),
        "the two fixture folders list the same files"
    );
    assert!(files.len() >= 6, "{files:?}");
    for f in &files {
        assert_eq!(
            fs::read(source.join(f)).unwrap(),
            fs::read(copy.join(f)).unwrap(),
            "fixtures/{f} differs from crates/pipedyn/fixtures/{f}; copy the crate's file over it"
        );
    }
}
