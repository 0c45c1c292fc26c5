"""Prints the constants of core/src/fast_atan2.hpp (needs mpmath).

(atan(t) - t) / t^3 as a polynomial in z = t^2 on [0, tan^2(pi/8)] by
Chebyshev interpolation at 60 digits, and m pi/4 (m = 0..4) split into a
high and a low double.
"""
import mpmath as mp

mp.mp.dps = 60


def g(z):
    if z == 0:
        return mp.mpf(-1) / 3
    t = mp.sqrt(z)
    return (mp.atan(t) - t) / (t * z)


coefficients, error = mp.chebyfit(g, [0, mp.tan(mp.pi / 8) ** 2], 11, error=True)
print("error", mp.nstr(error, 3))
print("coefficients, highest power first:", ", ".join(repr(float(c)) for c in coefficients))
high = [float(m * mp.pi / 4) for m in range(5)]
print("high:", ", ".join(map(repr, high)))
print("low:", ", ".join(repr(float(m * mp.pi / 4 - mp.mpf(h))) for m, h in enumerate(high)))
print("tan(pi/8):", repr(float(mp.tan(mp.pi / 8))))
