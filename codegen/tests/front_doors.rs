//! The two front doors give identical code: the macro expansion of a file's
//! text holds exactly the model module that the file door emits; macro
//! errors carry the spans of the offending tokens.

use codegen::problem::{emit, expand_macro, lower, parse_file};
use proc_macro2::TokenStream;
use std::path::Path;
use std::str::FromStr;

fn problem_path(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../generated/problems/{name}.traj"))
}

/// Formats the content of the single module a macro expansion produces.
fn module_body(tokens: TokenStream) -> (String, String) {
    let file: syn::File = syn::parse2(tokens).expect("expansion parses as items");
    assert_eq!(file.items.len(), 1, "one module");
    let syn::Item::Mod(m) = &file.items[0] else {
        panic!("expected a module");
    };
    let inner: Vec<syn::Attribute> = m
        .attrs
        .iter()
        .filter(|a| matches!(a.style, syn::AttrStyle::Inner(_)))
        .cloned()
        .collect();
    let items = m
        .content
        .as_ref()
        .map(|(_, i)| i.clone())
        .unwrap_or_default();
    let body = syn::File {
        shebang: None,
        attrs: inner,
        items,
    };
    (m.ident.to_string(), codegen::format::unparse(&body))
}

#[test]
fn macro_and_file_emit_identical_model_code() {
    for name in [
        "quadrotor_racing",
        "brachistochrone",
        "dubins_car",
        "powered_descent",
        "three_link_arm",
        "obstacle_field",
    ] {
        let path = problem_path(name);
        let text = std::fs::read_to_string(&path).expect("problem file");
        let from_file = emit::model_source(
            &lower::lower(&parse_file(&path).expect("parse")),
            emit::Real::F64,
        );
        let expansion = expand_macro(TokenStream::from_str(&text).expect("tokens"));
        let (module, body) = module_body(expansion);
        assert_eq!(module, name);
        assert!(body == from_file, "{name}: macro and file emission differ");
    }
}

#[test]
fn macro_errors_become_compile_errors_with_a_stub_module() {
    let text = "problem demo; state p { initial: 0 } control a; time { final: 1.0 } dynamics { d/dt p = a + wind; }";
    let out = expand_macro(TokenStream::from_str(text).expect("tokens")).to_string();
    assert!(out.contains("compile_error"), "{out}");
    assert!(out.contains("unknown name `wind`"), "{out}");
    assert!(
        out.contains("pub mod demo { }") || out.contains("pub mod demo {}"),
        "{out}"
    );
}

#[test]
fn scalar_setting_selects_f32_through_both_doors() {
    let text = "problem lite; settings { scalar: f32, nodes: 3 } state x { initial: 0 } control u; time { final: 1.0 } dynamics { d/dt x = u; }";
    let spec = codegen::problem::parse_str(text, "lite.traj").unwrap_or_else(|e| panic!("{e}"));
    let model = lower::lower(&spec);
    assert_eq!(emit::scalar_of(&model), emit::Real::F32);
    let from_file = emit::model_source(&model, emit::scalar_of(&model));
    assert!(from_file.contains("pub type Real = f32;"));
    let expansion = expand_macro(TokenStream::from_str(text).expect("tokens")).to_string();
    assert!(expansion.contains("pub type Real = f32 ;"), "{expansion}");
}
