#!/usr/bin/env python3
"""Least-squares fit of atan(x) = x * P(x^2) on [0, tan(pi/8)] for
sim_core/math/fast_atan2.h (odd polynomial, Chebyshev nodes, normal equations
solved in exact rational arithmetic). Prints the coefficients and the max error.
Run: python3 tools/math/fit_atan.py"""
import math
from fractions import Fraction

N_TERMS = 9          # x, x^3, ..., x^17
B = math.tan(math.pi / 8.0)
nodes = [0.5 * B * (1.0 - math.cos(math.pi * (k + 0.5) / 400)) for k in range(400)]

# Minimise sum (x P(x^2) - atan x)^2 / x^2, i.e. relative error: basis x^(2j).
A = [[Fraction(0)] * N_TERMS for _ in range(N_TERMS)]
b = [Fraction(0)] * N_TERMS
for x in nodes:
    if x == 0.0:
        continue
    phi = [Fraction(x) ** (2 * j) for j in range(N_TERMS)]
    y = Fraction(math.atan(x) / x)
    for i in range(N_TERMS):
        b[i] += phi[i] * y
        for j in range(N_TERMS):
            A[i][j] += phi[i] * phi[j]
# Gaussian elimination.
n = N_TERMS
for i in range(n):
    p = max(range(i, n), key=lambda r: abs(A[r][i]))
    A[i], A[p] = A[p], A[i]
    b[i], b[p] = b[p], b[i]
    for r in range(i + 1, n):
        f = A[r][i] / A[i][i]
        for c in range(i, n):
            A[r][c] -= f * A[i][c]
        b[r] -= f * b[i]
c = [Fraction(0)] * n
for i in reversed(range(n)):
    c[i] = (b[i] - sum(A[i][k] * c[k] for k in range(i + 1, n))) / A[i][i]
coef = [float(v) for v in c]

def approx(x):
    s = x * x
    p = 0.0
    for v in reversed(coef):
        p = p * s + v
    return x * p

err = max(abs(approx(B * k / 20000) - math.atan(B * k / 20000)) for k in range(20001))
for v in coef:
    print(repr(v))
print("max abs error on [0, tan(pi/8)]:", err)
