#!/usr/bin/env python3
"""Brenner's (1961) series for lambda, summed in 40-digit arithmetic (mpmath).

Writes data/brenner1961_lambda_mp40.csv, the reference the tests use to hold
the double-precision summation in reduced/src/brenner.cpp to 1e-10 relative.
The series (paper eq 5.6), with cosh(alpha) = 1 + gap/a:
  lambda = 4/3 sinh(a) sum_n n(n+1)/((2n-1)(2n+3)) [ (2 sinh((2n+1)a) + (2n+1) sinh(2a))
                                                     / (4 sinh^2((n+1/2)a) - (2n+1)^2 sinh^2(a)) - 1 ]
At 40 digits the plain form needs no rearrangement; terms are summed until
they fall below 1e-30 of the sum in the geometric tail.
Usage: python3 data/tools/brenner_mpmath.py > data/brenner1961_lambda_mp40.csv
"""
import mpmath as mp

mp.mp.dps = 40


def brenner(gap):
    gap = mp.mpf(gap)
    alpha = mp.acosh(1 + gap)
    sh = mp.sinh(alpha)
    total = mp.mpf(0)
    n = 1
    while True:
        k = 2 * n + 1
        num = 2 * mp.sinh(k * alpha) + k * mp.sinh(2 * alpha)
        den = 4 * mp.sinh((n + mp.mpf(1) / 2) * alpha) ** 2 - k * k * sh * sh
        term = mp.mpf(n * (n + 1)) / ((2 * n - 1) * (2 * n + 3)) * (num / den - 1)
        total += term
        if k * alpha > 2 and term < mp.mpf(10) ** -30 * total * (1 - mp.e ** (-2 * alpha)):
            return 4 * sh * total / 3, n
        n += 1


gaps = ["1e-8", "3e-8", "1e-7", "1e-6", "1e-5", "3e-5", "1e-4", "1e-3", "0.01", "0.03", "0.1", "0.3",
        "1", "3", "10", "30", "100", "300", "1000"]
print("# lambda = F/(6 pi mu a U) for a sphere moving normal to a no-slip plane, Brenner 1961 (Chem. Eng. Sci. 16:242)")
print("# computed by the bouncekit developers with data/tools/brenner_mpmath.py: direct summation in 40-digit")
print("# arithmetic (mpmath), cosh(alpha) = 1 + gap/a; the 20 significant digits printed are all exact")
print("# units: gap/a dimensionless, lambda dimensionless")
print("gap_over_a,lambda,terms")
for g in gaps:
    lam, n = brenner(g)
    print(f"{g},{mp.nstr(lam, 20)},{n}")
