"""Prints the constants of the packs' sine and cosine, core/src/pack.hpp (needs mpmath).

On r in [0, pi/4], z = r^2: (sin(r) - r) / r^3 and (cos(r) - 1 + z/2) / z^2
as polynomials in z of degree 5 by Chebyshev interpolation at 60 digits,
and pi/2 in three parts for the reduction x - n pi/2: the first two of 33
significant bits, so that n times them is exact for |n| < 2^20.
"""
import mpmath as mp

mp.mp.dps = 60
QUARTER = mp.pi / 4


def sine_rest(z):
    if z == 0:
        return mp.mpf(-1) / 6
    r = mp.sqrt(z)
    return (mp.sin(r) - r) / (r * z)


def cosine_rest(z):
    if z == 0:
        return mp.mpf(1) / 24
    r = mp.sqrt(z)
    return (mp.cos(r) - 1 + z / 2) / (z * z)


def leading_bits(x, bits):
    exponent = int(mp.floor(mp.log(x, 2)))
    scale = mp.mpf(2) ** (bits - 1 - exponent)
    return mp.floor(x * scale) / scale


for name, f, power in (("sine", sine_rest, 3), ("cosine", cosine_rest, 4)):
    coefficients, error = mp.chebyfit(f, [0, QUARTER**2], 6, error=True)
    print(name, "relative error", mp.nstr(error * QUARTER**power / (mp.sin(QUARTER)), 3))
    print(name, "coefficients, highest power first:", ", ".join(repr(float(c)) for c in coefficients))
half_pi = mp.pi / 2
first = leading_bits(half_pi, 33)
second = leading_bits(half_pi - first, 33)
print("pi/2 parts:", repr(float(first)), repr(float(second)), repr(float(half_pi - first - second)))
print("2/pi:", repr(float(2 / mp.pi)))
