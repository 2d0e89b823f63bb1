//! The committed validation report (`validation/`) is what the code produces now: a changed
//! result that is not regenerated (`boomdyn validate`) fails here, so the report cannot rot.

#[test]
fn committed_report_matches_the_code() {
    let model = boomdyn::model::load_model(None).unwrap();
    let files = boomdyn::report::generate(&model).unwrap();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("validation");
    for (name, bytes) in &files {
        let committed = std::fs::read(dir.join(name))
            .unwrap_or_else(|e| panic!("validation/{name}: {e}; run `boomdyn validate`"));
        assert!(
            committed == *bytes,
            "validation/{name} is stale: run `cargo run --release -- validate` and commit"
        );
    }
}
