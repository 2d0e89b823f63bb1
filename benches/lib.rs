//! The criterion benchmarks of boomdyn live in this package's `[[bench]]` targets
//! (`cargo bench -p boomdyn-benches`); the library itself is empty.
