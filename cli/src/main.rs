//! `babble`: the native command line on the `babble` core.
fn main() {}
