//! Every registered plugin: boundary models, slip models and terms (`pipedyn plugins`), as a typed report.
