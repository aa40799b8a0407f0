//! Records the optimisation level the engine is compiled with, so that a
//! slow check in a debug build can say how to make it fast
//! ([`clocksmith_symbolic::optimised_build`]).

fn main() {
    let level = std::env::var("OPT_LEVEL").unwrap_or_default();
    println!("cargo:rustc-env=CLOCKSMITH_ENGINE_OPT_LEVEL={level}");
    println!("cargo:rerun-if-changed=build.rs");
}
