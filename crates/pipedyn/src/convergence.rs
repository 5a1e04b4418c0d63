//! Convergence of the results with the truncation order (`pipedyn convergence`), as a typed report.
