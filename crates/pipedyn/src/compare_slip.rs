//! The first instability under each slip model (`pipedyn compare-slip`), as a typed report.
