//! Every change of stability over Γ_l (`pipedyn events`), as a typed report.
