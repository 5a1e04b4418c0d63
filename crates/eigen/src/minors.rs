//! Determinants and cofactor vectors of the 4 × 4 characteristic matrices,
//! shared by the exponential-basis scan ([`crate::modes`]) and the Krylov
//! basis ([`crate::small`]).

/// det of a 3 × 3 matrix (a minor of a 4 × 4 one).
fn det3(m: [[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// The three indices of 0..4 other than `k`, ascending.
fn others(k: usize) -> [usize; 3] {
    [[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]][k]
}

/// Cofactor vector of row `k`: v_j = (−1)^j det(B without row k, column j).
/// B·v vanishes in every row but k, where it equals ±det B.
pub(crate) fn cofactors(m: &[[f64; 4]; 4], k: usize) -> [f64; 4] {
    let rows = others(k);
    let mut v = [0.0; 4];
    for (j, vj) in v.iter_mut().enumerate() {
        let cols = others(j);
        let mut minor = [[0.0; 3]; 3];
        for (a, &r) in rows.iter().enumerate() {
            for (b, &c) in cols.iter().enumerate() {
                minor[a][b] = m[r][c];
            }
        }
        let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
        *vj = sign * det3(minor);
    }
    v
}

/// det B by expansion along row 0.
pub(crate) fn det4(m: &[[f64; 4]; 4]) -> f64 {
    let v = cofactors(m, 0);
    (0..4).map(|j| m[0][j] * v[j]).sum()
}
