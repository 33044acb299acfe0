// Links libseat: from $SEAT_LIB_DIR when set, else the repository's build/
// folder if it holds the library, else wherever the linker finds -lseat.
use std::env;
use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-env-changed=SEAT_LIB_DIR");
    let dir = env::var_os("SEAT_LIB_DIR").map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").unwrap()).join("../../../build")
    });
    if dir.join("libseat.so").exists() || env::var_os("SEAT_LIB_DIR").is_some() {
        println!("cargo:rustc-link-search=native={}", dir.display());
    }
    println!("cargo:rustc-link-lib=dylib=seat");
}
