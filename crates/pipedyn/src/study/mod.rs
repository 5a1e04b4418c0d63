//! Parameter studies: one scalar analysis over many samples of case keys (`pipedyn study`, `Case.study`).
