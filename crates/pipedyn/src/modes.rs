//! The beam eigenvalues μ_i of the case's ends (`pipedyn modes`), as a typed report.
