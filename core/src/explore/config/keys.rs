//! The names of a configuration's keys beyond the table of [`FIELDS`]: the
//! top-level keys of the nested form, and the "did you mean" hint every front
//! end gives for a misspelt key.
use alloc::format;
use alloc::vec::Vec;

use super::FIELDS;
use crate::Error;

/// The top-level keys of a configuration besides the flat keys of [`FIELDS`]:
/// `strategy`, `choice_space`, the two nested models and the playground's toy.
pub const NESTED_KEYS: &[&str] = &[
    "strategy",
    "choice_space",
    "sensorimotor",
    "interest",
    "playground",
];

/// The name a misspelt `key` most likely meant: the nearest of `candidates`
/// at most two edits away (Levenshtein distance, `key` lower-cased), the first
/// of the nearest on a tie. Every front end's "did you mean" hint.
#[must_use]
pub fn nearest_key<'a>(
    key: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    fn distance(a: &str, b: &str) -> usize {
        let b: Vec<char> = b.chars().collect();
        let mut row: Vec<usize> = (0..=b.len()).collect();
        for (i, ca) in a.chars().enumerate() {
            let mut prev = row[0];
            row[0] = i + 1;
            for (j, &cb) in b.iter().enumerate() {
                let next = (row[j + 1] + 1)
                    .min(row[j] + 1)
                    .min(prev + usize::from(ca != cb));
                prev = row[j + 1];
                row[j + 1] = next;
            }
        }
        row[b.len()]
    }
    let lower = key.to_ascii_lowercase();
    candidates
        .into_iter()
        .map(|c| (distance(&lower, c), c))
        .filter(|&(d, _)| d <= 2)
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| c)
}

pub(super) fn unknown_key(key: &str) -> Error {
    let keys: Vec<&str> = FIELDS.iter().map(|f| f.key).collect();
    let hint = nearest_key(key, NESTED_KEYS.iter().copied().chain(keys.iter().copied()))
        .map(|k| format!("did you mean `{k}`? "))
        .unwrap_or_default();
    Error::InvalidData(format!(
        "`{key}` is not a configuration field; {hint}the fields are strategy, choice_space, {}",
        keys.join(", ")
    ))
}
