//! The sound fixture: the samples the page's speaker button plays for the rest
//! articulation, computed natively with the core and committed as
//! `fixtures/sound.json`, which the end-to-end test (`tests/e2e/audio.test.mjs`)
//! compares the page's AudioBuffer against. This test recomputes it, so the
//! fixture cannot go stale: it fails when the core's sound changes, and
//! `BLESS=1 cargo test -p babble-web --test sound_fixture` rewrites it.
#![cfg(not(target_arch = "wasm32"))]

use babble::env::{VocalConfig, VocalTract, Voice};
use serde_json::{Value, json};

const PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/sound.json");

/// The page's speaker: F0 120 Hz, 0.5 s at 16 kHz (www/js/audio.js).
fn computed() -> Value {
    let vt = VocalTract::new(VocalConfig::default()).unwrap();
    let voice = Voice {
        f0_hz: 120.0,
        seconds: 0.5,
        sample_rate: 16_000,
    };
    let m = [0.0; 7];
    let samples = vt.sound(&m, &voice).unwrap();
    json!({
        "about": "The speaker button's sound for the rest articulation, computed natively by web/tests/sound_fixture.rs; tests/e2e/audio.test.mjs checks the page's AudioBuffer against it. Regenerate with BLESS=1 cargo test -p babble-web --test sound_fixture.",
        "f0_hz": voice.f0_hz,
        "seconds": voice.seconds,
        "sample_rate": voice.sample_rate,
        "m": m,
        "samples": samples,
    })
}

#[test]
fn the_sound_fixture_is_current() {
    let c = computed();
    if std::env::var_os("BLESS").is_some() {
        std::fs::write(PATH, serde_json::to_string(&c).unwrap() + "\n").unwrap();
        return;
    }
    let stored: Value =
        serde_json::from_str(&std::fs::read_to_string(PATH).expect("the fixture exists")).unwrap();
    assert_eq!(
        stored, c,
        "the core's sound changed: check why, then BLESS=1 cargo test -p babble-web --test sound_fixture"
    );
}
