//! Whether the compiler has the AVX-512 intrinsics (stable since Rust 1.89; the
//! crate's minimum is older): `cfg(mrctl_avx512)` compiles the lanes' AVX-512 kernel
//! (`src/closed_loop/lanes/`), else batches use AVX2 at most.

use std::process::Command;

fn main() {
    println!("cargo::rustc-check-cfg=cfg(mrctl_avx512)");
    println!("cargo::rerun-if-env-changed=RUSTC");
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let minor = Command::new(rustc)
        .arg("--version")
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        // "rustc 1.95.0 (...)"
        .and_then(|v| {
            v.split_whitespace()
                .nth(1)?
                .split('.')
                .nth(1)?
                .parse::<u32>()
                .ok()
        });
    if minor.is_some_and(|m| m >= 89) {
        println!("cargo::rustc-cfg=mrctl_avx512");
    }
}
