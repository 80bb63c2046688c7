//! The shared bad-input corpus (`tests/data/input_corpus.json`, also
//! replayed by the Python package's tests) on the command line: every case
//! exits 2 with one stderr line carrying the expected message, parameters
//! spelled as flags (`{lambda_e}` → `--lambda-e`).

use crate::common::{assert_all_rejected, leak};
use serde_json::Value;

/// The flag of the library's parameter `name`.
fn flag(name: &str) -> String {
    format!("--{}", name.replace('_', "-"))
}

/// `template` with every `{name}` replaced by its flag.
fn spelled(template: &str) -> String {
    let mut out = String::new();
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        let close = open + rest[open..].find('}').expect("an unclosed { in the corpus");
        out.push_str(&rest[..open]);
        out.push_str(&flag(&rest[open + 1..close]));
        rest = &rest[close + 1..];
    }
    out + rest
}

/// A corpus value as the command line writes it.
fn text(value: &Value) -> String {
    match value {
        Value::String(s) if s == "nan" => "NaN".into(),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

#[test]
fn shared_corpus_on_the_command_line() {
    let corpus: Value =
        serde_json::from_str(include_str!("../data/input_corpus.json")).expect("corpus is JSON");
    let cases = corpus["cases"].as_array().expect("a list of cases");
    assert!(cases.len() >= 30, "the corpus lost cases: {}", cases.len());
    assert_all_rejected(cases.iter().map(|case| {
        let mut args = vec![leak(case["job"].as_str().expect("a job").to_string())];
        for (name, value) in case["input"].as_object().expect("an input") {
            args.push(leak(format!("{}={}", flag(name), text(value))));
        }
        let message = leak(spelled(case["message"].as_str().expect("a message")));
        (args, message)
    }));
}
