#!/usr/bin/env python3
"""Derives the constants of templates/sin_cos.h.tmpl and the terms of its error bound (mpmath only).

Prints, for double and float:
  - pi/2 split for Cody-Waite: parts with B = digits - kbits significant bits (k * part exact for
    |k| < 2^kbits), then one part rounded to full precision, and what remains;
  - the smallest |x - k pi/2| over the floating-point x of the claimed range (every k scanned);
  - minimax (Remez) coefficients of sin r = r + r^3 S(r^2), cos r = 1 - r^2/2 + r^4 C(r^2) for
    relative error on |r| <= pi/4 (1 + margin), rounded to the target precision, and the relative
    error of the rounded polynomials;
  - a first-order running error bound of the kernel's evaluation (every rounding of sin_cos.h.tmpl's
    sin_cos, with the polynomials evaluated as there: Estrin's scheme for double, Horner's for float),
    pointwise over r, in ulp, on top of the final rounding's 0.5 ulp.
Run: python3 generator/codegen/sin_cos_minimax.py   (about two minutes)
"""
import struct

import mpmath as mp

mp.mp.dps = 60


def to_precision(x, p):
    return float(x) if p == 53 else struct.unpack('f', struct.pack('f', float(x)))[0]


def round_bits(v, bits):
    q = mp.mpf(2) ** (int(mp.floor(mp.log(abs(v), 2))) - bits + 1)
    return mp.nint(v / q) * q


def split_half_pi(p, kbits, exact_parts):
    parts, rest = [], mp.pi / 2
    for _ in range(exact_parts):
        parts.append(round_bits(rest, p - kbits))
        rest -= parts[-1]
    parts.append(round_bits(rest, p))
    return parts, rest - parts[-1]


def smallest_remainder(p, k_max):
    """min over k of the distance from k pi/2 to the nearest p-bit number (the closest x to a zero)."""
    best = mp.inf
    for k in range(1, k_max + 1):
        y = k * mp.pi / 2
        spacing = mp.mpf(2) ** (int(mp.floor(mp.log(y, 2))) - p + 1)
        best = min(best, abs(mp.nint(y / spacing) * spacing - y))
    return best


def remez(g, w, a, b, n, iterations=12, grid=3000):
    """Degree-n P minimising max |w (g - P)| on [a, b] (exchange on a fixed grid)."""
    xs = [a + (b - a) * (1 - mp.cos(mp.pi * i / (n + 1))) / 2 for i in range(n + 2)]
    for _ in range(iterations):
        A, rhs = mp.matrix(n + 2, n + 2), mp.matrix(n + 2, 1)
        for i, x in enumerate(xs):
            for j in range(n + 1):
                A[i, j] = x ** j
            A[i, n + 1] = (-1) ** i / w(x)
            rhs[i] = g(x)
        sol = mp.lu_solve(A, rhs)
        c = [sol[j] for j in range(n + 1)]
        pts = [a + (b - a) * i / grid for i in range(grid + 1)]
        vals = [w(x) * (g(x) - mp.polyval(c[::-1], x)) for x in pts]
        ext = [0] + [i for i in range(1, grid) if (vals[i] - vals[i - 1]) * (vals[i + 1] - vals[i]) <= 0] + [grid]
        sel = []
        for i in ext:
            if sel and mp.sign(vals[i]) == mp.sign(vals[sel[-1]]):
                if abs(vals[i]) > abs(vals[sel[-1]]):
                    sel[-1] = i
            else:
                sel.append(i)
        while len(sel) > n + 2:
            sel.pop(0 if abs(vals[sel[0]]) < abs(vals[sel[-1]]) else -1)
        if len(sel) < n + 2:
            break
        xs = [pts[i] for i in sel]
    return c


def rounded_minimax(p, degree, R):
    root = mp.sqrt
    g_sin = lambda z: (mp.sin(root(z)) - root(z)) / root(z) ** 3
    w_sin = lambda z: root(z) ** 3 / mp.sin(root(z))
    g_cos = lambda z: (mp.cos(root(z)) - 1 + z / 2) / z ** 2
    w_cos = lambda z: z ** 2 / mp.cos(root(z))
    tiny = mp.mpf('1e-24')
    S = [to_precision(x, p) for x in remez(g_sin, w_sin, tiny, R * R, degree)]
    C = [to_precision(x, p) for x in remez(g_cos, w_cos, tiny, R * R, degree)]
    err_s = err_c = mp.mpf(0)
    for i in range(1, 20001):
        r = R * i / 20000
        z = r * r
        err_s = max(err_s, abs((r + r ** 3 * mp.polyval(S[::-1], z)) / mp.sin(r) - 1))
        err_c = max(err_c, abs((1 - z / 2 + z * z * mp.polyval(C[::-1], z)) / mp.cos(r) - 1))
    return S, C, err_s, err_c


def tail_bound(p, parts, kbits):
    """(a, b) with |r_lo| <= a u |r| + b for reduce's r (the last partial remainder) and r_lo (the sum
    of the two_sum errors e_j and of -k times the rounded last part), for |k| < 2^kbits.

    With m exact parts, r_1 = x - k P_1 is exact and r_j + e_j = r_(j-1) - k P_j exactly for
    j = 2 .. m, r = r_m. |e_j| <= u |r_j| and |r_j| <= |r| + sum_(i > j) |k P_i| (to first order), so
    sum |e_j| <= (m - 1) u |r| + u sum_j sum_(i > j) |k P_i|; add |k P_(m+1)|. The factor (1 + u)^(2m)
    covers the roundings of the sum and the second-order terms left out."""
    u = mp.mpf(2) ** -p
    m = len(parts) - 1
    k = mp.mpf(2) ** kbits
    grown = (1 + u) ** (2 * m)
    nested = sum(k * abs(parts[i]) for j in range(1, m) for i in range(j + 1, m))
    return (m - 1) * grown, grown * (u * nested + k * abs(parts[m]))


def evaluation_bound(p, S, C, R, approx_s, approx_c, scheme, tail, n=4000):
    """max over r of (error of sin_cos's evaluation except the final rounding) / (u |result|).

    scheme: how sin_tail and cos_tail evaluate their polynomial, 'horner' (float) or 'estrin' (double:
    c0 + z Q, Q from pairs c[2i-1] + c[2i] z by Horner in z^2 over the pairs). tail: tail_bound's
    (a, b), the largest |r_lo| at r."""
    u = mp.mpf(2) ** -p
    worst_s = worst_c = mp.mpf(0)

    def horner(coefs, z, ez):
        q, e = mp.mpf(coefs[-1]), mp.mpf(0)
        for a in reversed(coefs[:-1]):
            m = q * z
            em = z * e + abs(q) * ez + u * abs(m)
            q = m + a
            e = em + u * abs(q)
        return q, e

    def pairs_then_horner(coefs, z, ez):
        """Q = (c0 + c1 z) + z^2 ((c2 + c3 z) + z^2 (...)), a last odd coefficient on its own."""
        z2 = z * z
        ez2 = 2 * z * ez + u * z2
        pairs = []
        for i in range(0, len(coefs), 2):
            if i + 1 == len(coefs):
                pairs.append((mp.mpf(coefs[i]), mp.mpf(0)))
                continue
            m = mp.mpf(coefs[i + 1]) * z
            em = abs(coefs[i + 1]) * ez + u * abs(m)
            v = coefs[i] + m
            pairs.append((v, em + u * abs(v)))
        q, e = pairs[-1]
        for v, ev in reversed(pairs[:-1]):
            m = q * z2
            em = z2 * e + abs(q) * ez2 + u * abs(m)
            q = v + m
            e = ev + em + u * abs(q)
        return q, e

    def estrin(coefs, z, ez):
        """c0 + z Q(z) with Q by pairs_then_horner: the largest term, c0, is added once, last."""
        Q, eQ = pairs_then_horner(coefs[1:], z, ez)
        m = z * Q
        em = z * eQ + abs(Q) * ez + u * abs(m)
        q = coefs[0] + m
        return q, em + u * abs(q)

    polynomial = estrin if scheme == 'estrin' else horner

    c6 = mp.mpf(to_precision(mp.mpf(1) / 6, p))  # the kernel's one_sixth and one_twenty_fourth
    c24 = mp.mpf(to_precision(mp.mpf(1) / 24, p))
    for i in range(1, n + 1):
        r = R * i / n
        r_lo = tail[0] * u * r + tail[1]
        z = r * r
        ez = u * z
        P, eP = polynomial(S, z, ez)
        A, eA = r * z, r * ez + u * r * z
        B = A * P
        eB = abs(P) * eA + A * eP + u * abs(B)
        # L = r_lo - h r_lo, h = z/2 - (z z) c24 (c24 = 1/24 rounded): h's error (z's, z z's, the
        # roundings, c24's), the product's and the difference's roundings, and 1 - h against cos r.
        h = z / 2 - z * z / 24
        eh = ez / 2 + (2 * z * ez + u * z * z) * c24 + u * z * z * c24 + u * h + z * z * abs(c24 - mp.mpf(1) / 24)
        L = r_lo - h * r_lo
        eL = r_lo * eh + u * h * r_lo + u * abs(L) + r_lo * z ** 3 / 720 * mp.mpf('1.01')
        tau = B + L
        e_sin = eB + eL + u * abs(tau) + approx_s * mp.sin(r) + r_lo ** 2
        worst_s = max(worst_s, e_sin / (u * mp.sin(r)))
        Q, eQ = polynomial(C, z, ez)
        zz = z * z
        D = zz * Q
        eD = abs(Q) * (2 * z * ez + u * zz) + zz * eQ + u * abs(D)
        # G = (r - (r z) c6) r_lo with c6 = 1/6 rounded: its roundings (each times r_lo), c6's, and
        # r - r z / 6 against sin r.
        G = (r - r * z / 6) * r_lo
        eG = (r_lo * (eA / 6 + u * r * z / 6 + u * r + r * z * abs(c6 - mp.mpf(1) / 6)) +
              u * G + r_lo * r * z * z / 120 * mp.mpf('1.01'))
        corr = D - G
        # corr and its sum with the exact rounding error of w = 1 - z/2 are rounded; z's own error
        # moves z/2 by ez/2.
        e_cos = eD + eG + 2 * u * abs(corr) + ez / 2 + approx_c * mp.cos(r) + r_lo ** 2
        worst_c = max(worst_c, e_cos / (u * mp.cos(r)))
    return worst_s, worst_c


for name, p, kbits, exact_parts, degree, margin, scheme in (('double', 53, 16, 3, 5, mp.mpf(2) ** -30, 'estrin'),
                                                             ('float', 24, 13, 4, 2, mp.mpf(2) ** -8, 'horner')):
    print(f'== {name}: |k| < 2^{kbits}, |x| < {float((2 ** kbits - 0.5) * mp.pi / 2):.0f}')
    parts, rest = split_half_pi(p, kbits, exact_parts)
    print('  pi/2 parts:', [repr(to_precision(x, p)) for x in parts], ' remainder 2^%.1f' % mp.log(abs(rest), 2))
    print('  smallest |x - k pi/2|: 2^%.1f' % mp.log(smallest_remainder(p, 2 ** kbits - 1), 2))
    R = mp.pi / 4 * (1 + margin)
    S, C, err_s, err_c = rounded_minimax(p, degree, R)
    print('  sin coefficients:', [repr(x) for x in S], ' relative error', mp.nstr(err_s, 4))
    print('  cos coefficients:', [repr(x) for x in C], ' relative error', mp.nstr(err_c, 4))
    tail = tail_bound(p, parts, kbits)
    print('  |r_lo| <= %s u |r| + %s' % (mp.nstr(tail[0], 6), mp.nstr(tail[1], 3)))
    ws, wc = evaluation_bound(p, S, C, R, err_s, err_c, scheme, tail)
    print('  evaluation (%s) incl. approximation: sin %s ulp, cos %s ulp (+ 0.5 ulp final rounding)' %
          (scheme, mp.nstr(ws, 3), mp.nstr(wc, 3)))
