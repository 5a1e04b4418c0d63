//! The complex frequencies at one or more Γ_l (`pipedyn frequencies`), as a typed report.
