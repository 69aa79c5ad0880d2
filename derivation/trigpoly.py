"""Exact simplification of rational functions in sin/cos of the joint angles.

Expressions are mapped to polynomials (sympy ``Poly``, rational coefficients) in
s_j = sin α_j, c_j = cos α_j and the model's parameters, reduced modulo s_j² + c_j² = 1
(every s_j² is eliminated, so the normal form is unique), and a quotient N/D is cancelled
by the polynomial gcd of all its entries. Nothing is approximated.
"""

from collections import defaultdict
from collections.abc import Sequence
from math import comb

import sympy as sp
from sympy.polys.modulargcd import modgcd_multivariate


class TrigRing:
    """Polynomials in sin/cos of ``angles`` with coefficients polynomial in ``params``."""

    def __init__(self, angles: Sequence[sp.Symbol], params: Sequence[sp.Symbol]):
        self.angles = tuple(angles)
        self.sines = tuple(sp.Symbol(f"_sin_{a.name}") for a in self.angles)
        self.cosines = tuple(sp.Symbol(f"_cos_{a.name}") for a in self.angles)
        self.gens = (*self.sines, *self.cosines, *params, sp.pi)
        n = len(self.angles)
        self._pairs = [(j, n + j) for j in range(n)]  # (sine index, cosine index) in gens
        self._to_poly = {}
        self._to_trig = {}
        for a, s, c in zip(self.angles, self.sines, self.cosines, strict=True):
            self._to_poly[sp.sin(a)] = s
            self._to_poly[sp.cos(a)] = c
            self._to_trig[s] = sp.sin(a)
            self._to_trig[c] = sp.cos(a)

    def poly(self, expr: sp.Expr) -> sp.Poly:
        """Reduced polynomial of a trigonometric expression (sums of angles allowed)."""
        e = sp.expand_trig(sp.sympify(expr)).xreplace(self._to_poly)
        if e.atoms(sp.sin, sp.cos):
            raise ValueError(
                f"not a polynomial in sin/cos of {self.angles}: {e.atoms(sp.sin, sp.cos)}"
            )
        return self.reduce(sp.Poly(e, *self.gens, domain="QQ"))

    def reduce(self, p: sp.Poly) -> sp.Poly:
        """Normal form modulo s² + c² = 1: s^(2q+r) → s^r (1 − c²)^q."""
        out: dict[tuple, object] = defaultdict(lambda: sp.QQ.zero)
        for monom, coeff in p.rep.to_dict().items():  # native rationals: fast arithmetic
            expansions = [(list(monom), coeff)]
            for i_s, i_c in self._pairs:
                q, r = divmod(monom[i_s], 2)
                if q == 0:
                    continue
                new = []
                for m, cf in expansions:
                    for t in range(q + 1):  # (1 − c²)^q = Σ C(q,t) (−1)^t c^(2t)
                        m2 = list(m)
                        m2[i_s] = r
                        m2[i_c] = m[i_c] + 2 * t
                        new.append((m2, cf * comb(q, t) * (-1) ** t))
                expansions = new
            for m, cf in expansions:
                out[tuple(m)] += cf
        terms = {m: c for m, c in out.items() if c}
        return sp.Poly.from_dict(terms, *self.gens, domain="QQ")  # {} is the zero polynomial

    def d_dangle(self, p: sp.Poly, j: int) -> sp.Poly:
        """Exact ∂p/∂α_j, reduced: ∂(s^a c^b)/∂α = a s^(a−1) c^(b+1) − b s^(a+1) c^(b−1)
        (s = sin α_j, c = cos α_j), term by term."""
        i_s, i_c = self._pairs[j]
        out: dict[tuple, object] = defaultdict(lambda: sp.QQ.zero)
        for monom, coeff in p.rep.to_dict().items():
            for power, up, down, sign in ((monom[i_s], i_c, i_s, 1), (monom[i_c], i_s, i_c, -1)):
                if power:
                    m = list(monom)
                    m[down] -= 1
                    m[up] += 1
                    out[tuple(m)] += coeff * (sign * power)
        terms = {m: c for m, c in out.items() if c}
        return self.reduce(sp.Poly.from_dict(terms, *self.gens, domain="QQ"))

    def expr(self, p: sp.Poly) -> sp.Expr:
        """Back to sin/cos of the angles, collected by trigonometric monomial.

        Σ_m P_m(params) · sin^i cos^j …: the form CSE and numeric substitution work best on.
        """
        n_trig = 2 * len(self.angles)
        trig = [self._to_trig[g] for g in self.gens[:n_trig]]
        params = self.gens[n_trig:]
        groups: dict[tuple, list] = defaultdict(list)
        for monom, coeff in p.terms():
            powers = [g**k for g, k in zip(params, monom[n_trig:], strict=True) if k]
            term = sp.Mul(p.domain.to_sympy(coeff), *powers)
            groups[monom[:n_trig]].append(term)
        return sp.Add(
            *[
                sp.Add(*terms) * sp.Mul(*[g**k for g, k in zip(trig, m, strict=True) if k])
                for m, terms in groups.items()
            ]
        )


def cancel_common_factor(numerators: Sequence[sp.Poly], denominator: sp.Poly):
    """Divide all numerators and the denominator by their common gcd; make D's LC positive.

    The gcd is their common monomial times the gcd of what is left, computed by the modular
    (Brown–Zippel) algorithm over the integers: exact, and several times faster here than the
    heuristic gcd ``Poly.gcd`` uses on these polynomials (4.5 s of the high-Re derivation,
    whose common factor is the monomial π²). The result does not depend on the algorithm:
    the gcd is unique up to a constant, and D's leading coefficient is divided out."""
    live = [p for p in (denominator, *numerators) if not p.is_zero]
    monomial = tuple(min(m) for m in zip(*(p.terms_gcd()[0] for p in live), strict=True))
    rest = _integer_gcd([p.terms_gcd()[1] for p in live])
    # dividing by a monomial shifts exponents (the generic division took seconds)
    numerators = [_divide_monomial(n, monomial) for n in numerators]
    denominator = _divide_monomial(denominator, monomial)
    if not rest.is_ground:
        numerators = [n.exquo(rest) for n in numerators]
        denominator = denominator.exquo(rest)
    lc = denominator.LC()
    return [n.quo_ground(lc) for n in numerators], denominator.quo_ground(lc)


def _divide_monomial(p: sp.Poly, monomial: tuple[int, ...]) -> sp.Poly:
    """p / x^monomial, exactly, for a monomial dividing p."""
    if p.is_zero or not any(monomial):
        return p
    terms = {
        tuple(a - b for a, b in zip(m, monomial, strict=True)): c
        for m, c in p.rep.to_dict().items()
    }
    return sp.Poly.from_dict(terms, *p.gens, domain=p.domain)


def _integer_gcd(polys: Sequence[sp.Poly]) -> sp.Poly:
    """gcd of nonzero polynomials with rational coefficients (up to a constant), by modgcd
    over ZZ."""
    gens = polys[0].gens
    ring, *_ = sp.ring([str(g) for g in gens], sp.ZZ)

    def integer(p):
        return ring.from_dict(dict(p.clear_denoms(convert=True)[1].rep.to_dict()))

    g = integer(polys[0])
    for p in polys[1:]:
        if g.is_ground:
            break
        g = modgcd_multivariate(g, integer(p))[0]
    return sp.Poly.from_dict(dict(g.to_dict()), *gens, domain="QQ")
