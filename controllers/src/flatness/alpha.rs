//! The root α of F(α) = h sin(γ − α) + c_z(α, 0) = 0 (22), nearest the previous one.

use super::Flatness;

impl Flatness {
    /// F(α) (22) and ∂F/∂α (86) in f64.
    #[inline]
    pub(super) fn f_alpha(&self, h: f64, gamma: f64, alpha: f64) -> (f64, f64) {
        let l = self.aero.table.longitudinal(alpha);
        let (s, c) = (gamma - alpha).sin_cos();
        (h * s + l.c_z, -h * c + l.dc_z)
    }

    /// Root of (22) nearest `alpha_prev`: Newton from `alpha_prev`, accepted if it converges
    /// within 0.1 rad; otherwise the nearest sign change on a 1° scan outward from
    /// `alpha_prev`, refined by safeguarded Newton–bisection.
    pub fn solve_alpha(&self, h: f64, gamma: f64, alpha_prev: f64) -> Option<f64> {
        let tol = 1e-13;
        let mut a = alpha_prev;
        for _ in 0..12 {
            let (f, df) = self.f_alpha(h, gamma, a);
            if df == 0.0 || !df.is_finite() {
                break;
            }
            let step = (f / df).clamp(-0.2, 0.2);
            a -= step;
            if step.abs() < tol {
                if (a - alpha_prev).abs() <= 0.1 {
                    return Some(a);
                }
                break;
            }
        }
        self.scan_alpha(h, gamma, alpha_prev)
    }

    fn scan_alpha(&self, h: f64, gamma: f64, alpha_prev: f64) -> Option<f64> {
        let step = 1f64.to_radians();
        let f0 = self.f_alpha(h, gamma, alpha_prev).0;
        if f0 == 0.0 {
            return Some(alpha_prev);
        }
        let (mut up_a, mut up_f) = (alpha_prev, f0);
        let (mut dn_a, mut dn_f) = (alpha_prev, f0);
        for k in 1..=181 {
            let ua = alpha_prev + k as f64 * step;
            let da = alpha_prev - k as f64 * step;
            let uf = self.f_alpha(h, gamma, ua).0;
            let df = self.f_alpha(h, gamma, da).0;
            let up = (up_f * uf <= 0.0).then(|| self.refine(h, gamma, up_a, ua, up_f));
            let dn = (dn_f * df <= 0.0).then(|| self.refine(h, gamma, da, dn_a, df));
            match (up, dn) {
                (Some(u), Some(d)) => {
                    return Some(if (u - alpha_prev).abs() <= (alpha_prev - d).abs() {
                        u
                    } else {
                        d
                    });
                }
                (Some(u), None) => return Some(u),
                (None, Some(d)) => return Some(d),
                (None, None) => {}
            }
            (up_a, up_f, dn_a, dn_f) = (ua, uf, da, df);
        }
        None
    }

    /// Safeguarded Newton–bisection on `[lo, hi]` with `F(lo) = f_lo`, sign change inside.
    fn refine(&self, h: f64, gamma: f64, mut lo: f64, mut hi: f64, f_lo: f64) -> f64 {
        let lo_negative = f_lo < 0.0;
        let mut a = 0.5 * (lo + hi);
        for _ in 0..100 {
            let (f, df) = self.f_alpha(h, gamma, a);
            if f == 0.0 {
                return a;
            }
            if (f < 0.0) == lo_negative {
                lo = a;
            } else {
                hi = a;
            }
            let newton = a - f / df;
            let next = if df != 0.0 && newton > lo.min(hi) && newton < lo.max(hi) {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if (next - a).abs() < 1e-14 || (hi - lo).abs() < 1e-14 {
                return next;
            }
            a = next;
        }
        a
    }
}
