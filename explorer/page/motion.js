/* swimgeom explorer, motion: SE(2), strokes (as swimgeom.model.strokes, period 1), the FMU's
 * adaptive sixth-order Magnus integrator ported, and Gauss quadrature along a stroke. The one
 * piece of hand-written numerics besides the interface; the body velocity comes from a model
 * (models.js) built on the generated physics. */
(function (root) {
"use strict";

/* ---------------- SE(2): (x, y, theta), right action g' = g xi ---------------- */

function compose(g, h) {
  const c = Math.cos(g[2]), s = Math.sin(g[2]);
  return [g[0] + c * h[0] - s * h[1], g[1] + s * h[0] + c * h[1], g[2] + h[2]];
}

function inverse(g) {
  const c = Math.cos(g[2]), s = Math.sin(g[2]);
  return [-c * g[0] - s * g[1], s * g[0] - c * g[1], -g[2]];
}

/* g <- g exp(w), accurate to rounding (the FMU's compose_exp): below |th| = 1e-8,
   sin th / th = 1 and (1 - cos th) / th = th / 2 to rounding; above, 2 sin^2(th/2) / th has no
   cancellation. */
function composeExp(g, w) {
  const th = w[2];
  let a, b;
  if (Math.abs(th) < 1e-8) {
    a = 1;
    b = th / 2;
  } else {
    const s = Math.sin(th / 2);
    a = Math.sin(th) / th;
    b = 2 * s * s / th;
  }
  const dx = a * w[0] - b * w[1], dy = b * w[0] + a * w[1];
  const c = Math.cos(g[2]), s = Math.sin(g[2]);
  g[0] += c * dx - s * dy;
  g[1] += s * dx + c * dy;
  g[2] += th;
}

/* se(2) bracket with the sign for right action (the FMU's rbracket). */
function rbracket(a, b, out) {
  out[0] = a[2] * b[1] - b[2] * a[1];
  out[1] = -a[2] * b[0] + b[2] * a[0];
  out[2] = 0;
}

/* ---------------- strokes (as swimgeom.model.strokes: period 1) ---------------- */

function polygon(vertices) {
  const n = vertices.length;
  const breaks = Array.from({ length: n + 1 }, (_, k) => k / n);
  return {
    kind: "polygon", vertices, breaks,
    at(t, out) {
      const k = Math.min(n - 1, Math.max(0, Math.floor(t * n)));
      const u = t * n - k, a = vertices[k], b = vertices[(k + 1) % n];
      out[0] = a[0] + u * (b[0] - a[0]);
      out[1] = a[1] + u * (b[1] - a[1]);
      out[2] = n * (b[0] - a[0]);
      out[3] = n * (b[1] - a[1]);
    },
  };
}

function fourier(mean, cos, sin) {
  return {
    kind: "fourier", mean, cos, sin, breaks: [0, 1],
    at(t, out) {
      out[0] = mean[0]; out[1] = mean[1]; out[2] = 0; out[3] = 0;
      for (let k = 0; k < cos.length; ++k) {
        const w = 2 * Math.PI * (k + 1), ph = w * t, c = Math.cos(ph), s = Math.sin(ph);
        for (let j = 0; j < 2; ++j) {
          out[j] += cos[k][j] * c + sin[k][j] * s;
          out[2 + j] += w * (-cos[k][j] * s + sin[k][j] * c);
        }
      }
    },
  };
}

function purcellSquare(a) {
  return polygon([[a, a], [a, -a], [-a, -a], [-a, a]]);
}

function ellipse(c1, c2, a, b, tilt, clockwise) {
  const u = [Math.cos(tilt), Math.sin(tilt)], v = [-Math.sin(tilt), Math.cos(tilt)];
  const sign = clockwise ? -1 : 1;
  return fourier([c1, c2], [[a * u[0], a * u[1]]], [[sign * b * v[0], sign * b * v[1]]]);
}

/* ---------------- integration: the FMU's adaptive sixth-order Magnus scheme ---------------- */

const GAUSS3 = [0.5 - 0.3872983346207417, 0.5, 0.5 + 0.3872983346207417];

/* g <- g * (motion over [t0, t1] of the stroke), splitting at the stroke's corners. Returns the
 * number of steps, or throws where the connection is singular along the stroke. */
function integrateSpan(model, stroke, t0, t1, g, tol) {
  const cuts = [t0, ...stroke.breaks.filter((b) => b > t0 && b < t1), t1];
  let steps = 0;
  for (let i = 0; i + 1 < cuts.length; ++i) steps += integratePiece(model, stroke, cuts[i], cuts[i + 1], g, tol);
  return steps;
}

function integratePiece(model, stroke, t, tEnd, g, tol) {
  const x = [new Float64Array(3), new Float64Array(3), new Float64Array(3)];
  const r = new Float64Array(4);
  const a1 = [0, 0, 0], a2 = [0, 0, 0], a3 = [0, 0, 0], c1 = [0, 0, 0], c2 = [0, 0, 0];
  const u = [0, 0, 0], v = [0, 0, 0], w6 = [0, 0, 0], w4 = [0, 0, 0];
  let h = Math.min(tEnd - t, 1 / 16), steps = 0;
  while (t < tEnd) {
    const proposed = h, last = t + h >= tEnd;
    if (last) h = tEnd - t;
    for (let i = 0; i < 3; ++i) {
      stroke.at(t + GAUSS3[i] * h, r);
      if (!model.xi(r[0], r[1], r[2], r[3], x[i])) throw new Error("the connection is singular along this stroke");
    }
    for (let i = 0; i < 3; ++i) {
      a1[i] = h * x[1][i];
      a2[i] = 1.2909944487358056 * h * (x[2][i] - x[0][i]); /* sqrt(15)/3 */
      a3[i] = 10 / 3 * h * (x[2][i] - 2 * x[1][i] + x[0][i]);
    }
    rbracket(a1, a2, c1);
    for (let i = 0; i < 3; ++i) u[i] = 2 * a3[i] + c1[i];
    rbracket(a1, u, c2);
    for (let i = 0; i < 3; ++i) {
      c2[i] *= -1 / 60;
      u[i] = -20 * a1[i] - a3[i] + c1[i];
      v[i] = a2[i] + c2[i];
    }
    rbracket(u, v, w6);
    let err = 0;
    for (let i = 0; i < 3; ++i) {
      w4[i] = a1[i] + a3[i] / 12 - c1[i] / 12;
      w6[i] = a1[i] + a3[i] / 12 + w6[i] / 240;
      err = Math.max(err, Math.abs(w6[i] - w4[i]) / (tol * (1 + Math.abs(g[i]))));
    }
    if (!Number.isFinite(err)) throw new Error("the body velocity is not finite along this stroke");
    if (err <= 1) {
      composeExp(g, w6);
      t = last ? tEnd : t + h;
      ++steps;
    }
    h = (last && err <= 1 ? Math.max(h, proposed) : h) *
      (err < 5.7665e-4 ? 4 : Math.min(4, Math.max(0.2, 0.9 * Math.pow(err, -0.2))));
    if (h < 1e-14 || steps > 1e6) throw new Error("the integration made no progress");
  }
  return steps;
}

/* ---------------- quadrature along a stroke ---------------- */

const GL8 = (() => {
  const x = [-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363];
  const w = [0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763];
  return { x, w };
})();

/* Gauss nodes (t, weight, r1, r2, v1, v2) over every smooth piece of the stroke. */
function strokeNodes(stroke) {
  const pieces = stroke.breaks.length - 1;
  const per = Math.max(1, Math.ceil(64 / pieces));
  const out = [], r = new Float64Array(4);
  for (let p = 0; p < pieces; ++p) {
    const a = stroke.breaks[p], b = stroke.breaks[p + 1], h = (b - a) / per;
    for (let i = 0; i < per; ++i) {
      for (let q = 0; q < 8; ++q) {
        const t = a + h * (i + (GL8.x[q] + 1) / 2);
        stroke.at(t, r);
        out.push([t, h * GL8.w[q] / 2, r[0], r[1], r[2], r[3]]);
      }
    }
  }
  return out;
}

root.swimgeomMotion = {
  compose, inverse, polygon, fourier, purcellSquare, ellipse, integrateSpan, strokeNodes,
};
})(globalThis);
