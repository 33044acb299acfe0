//! One source of truth: the declarations of seat-sys, read back from the
//! tables its macros record, must be exactly the ABI of seat.h as
//! bindings/abi_manifest.py reads it (names from the header; sizes, offsets
//! and values from the C compiler; functions checked against
//! docs/symbols.txt). A function, struct field or constant the crate does not
//! know, or knows differently, fails. $SEAT_ABI_HEADER and $SEAT_ABI_SYMBOLS
//! point it at other copies.
use seat_sys::abi;
use std::path::PathBuf;
use std::process::Command;

fn alias(name: &str) -> Option<&'static str> {
    abi::ALIASES.iter().find(|(a, _)| *a == name).map(|(_, t)| *t)
}

fn constant(name: &str) -> Option<i64> {
    match abi::CONSTANTS.iter().find(|(c, _)| *c == name).map(|(_, v)| *v) {
        Some(abi::Value::Integer(v)) => Some(v),
        _ => None,
    }
}

fn value(v: &abi::Value) -> String {
    match v {
        abi::Value::Integer(i) => i.to_string(),
        abi::Value::Double(bits) => format!("double:{:016x}", bits),
    }
}

/// A Rust type as written in the declarations, in the manifest's C spelling.
fn c_type(rust: &str) -> String {
    let t: String = rust.chars().filter(|c| !c.is_whitespace()).collect();
    if let Some(rest) = t.strip_prefix("*const").or_else(|| t.strip_prefix("*mut")) {
        return c_type(rest) + "*";
    }
    if let Some(inner) = t.strip_prefix("Option<").and_then(|r| r.strip_suffix('>')) {
        return c_type(inner);
    }
    if let Some(inner) = t.strip_prefix('[').and_then(|r| r.strip_suffix(']')) {
        let (elem, len) = inner.split_once(';').expect("an array type");
        let n = len.parse::<i64>().ok().or_else(|| constant(len)).expect("an array length");
        return format!("{}[{}]", c_type(elem), n);
    }
    let scalar = match t.as_str() {
        "i32" => "int32_t",
        "u32" => "uint32_t",
        "u64" => "uint64_t",
        "u8" => "uint8_t",
        "f32" => "float",
        "f64" => "double",
        "c_void" => "void",
        "c_char" => "char",
        "()" => "void",
        other => return alias(other).map(c_type).unwrap_or_else(|| other.to_string()),
    };
    scalar.to_string()
}

fn signature(f: &abi::Function) -> String {
    let params: Vec<String> = f.params.iter().map(|p| c_type(p)).collect();
    format!("{}: {} ({})", f.name, c_type(f.ret), params.join(", "))
}

fn wrapper_manifest() -> Vec<String> {
    let mut out: Vec<String> =
        abi::CONSTANTS.iter().map(|(n, v)| format!("const {} = {}", n, value(v))).collect();
    out.extend(abi::MACROS.iter().map(|(n, a)| format!("macro {}({})", n, a)));
    out.extend(abi::OPAQUE.iter().map(|n| format!("opaque {}", n)));
    out.extend(abi::CALLBACKS.iter().map(|f| format!("callback {}", signature(f))));
    for s in abi::struct_layouts() {
        out.push(format!("struct {}: size {}", s.name, s.size));
        for f in &s.fields {
            out.push(format!("field {}.{} @{}: {}", s.name, f.name, f.offset, c_type(f.ty)));
        }
    }
    out.extend(abi::FUNCTIONS.iter().map(|f| format!("function {}", signature(f))));
    out.sort();
    out
}

#[test]
fn declarations_match_seat_h() {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../..");
    let ours = std::env::temp_dir().join(format!("seat-sys-abi-{}.txt", std::process::id()));
    std::fs::write(&ours, wrapper_manifest().join("\n") + "\n").unwrap();
    let mut cmd = Command::new("python3");
    cmd.arg(repo.join("bindings/abi_manifest.py"))
        .arg("--compare")
        .arg(&ours)
        .arg("--wrapper")
        .arg("bindings/rust (seat-sys)");
    for (var, flag) in [("SEAT_ABI_HEADER", "--header"), ("SEAT_ABI_SYMBOLS", "--symbols")] {
        if let Some(path) = std::env::var_os(var) {
            cmd.arg(flag).arg(path);
        }
    }
    let out = cmd.output().expect("python3 runs bindings/abi_manifest.py");
    std::fs::remove_file(&ours).ok();
    let report =
        String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
    println!("{}", report);
    assert!(out.status.success(), "\n{}", report);
}

#[test]
fn the_library_is_the_version_declared_or_newer() {
    let v = unsafe { seat_sys::seat_version_number() };
    assert_eq!(v / 10000, seat_sys::SEAT_VERSION_MAJOR);
    assert!(v >= seat_sys::SEAT_VERSION_NUMBER);
}
