//! Algorithm 1 and the strategies of Table I (Sections III–IV).
