//! ω of the lowest orders over a grid of Γ_l (`pipedyn sweep`), as a typed report.
