// Reproduction of Hatton & Choset, "Connection vector fields and optimized coordinates for
// swimming systems at low and high Reynolds numbers", rebuilt from this repository's results.
// Every number below is read from results/paper/numbers.json; every figure from results/figures.
#set document(title: "Connection vector fields and optimized coordinates for three-link swimmers: a reproduction", date: none)
#set page(paper: "a4", margin: 2cm, numbering: "1")
#set text(size: 10pt)
#set par(justify: true)
#set heading(numbering: "1.")
#set math.equation(numbering: "(1)")

#let N = json("/results/paper/numbers.json")
#let low = N.cases.low_re
#let high = N.cases.high_re
#let pf = N.cases.high_re_potential_flow
#let cp = N.cases.high_re_coupled
#let dc = N.cases.high_re_decoupled
#let tc = N.tables.high_re_coupled
#let S = N.strokes
#let r(x, d: 3) = str(calc.round(x, digits: d))
#let pct(x) = str(calc.round(100 * x, digits: 2)) + " %"
// a table as a float, like the figures: kept whole, placed where it fits
#let float-table(caption, ..args) = figure(table(..args), placement: auto, caption: caption)
// the circle and Purcell square that beat the low-Re speed-optimal stroke, if any (name, record)
#let families = (("circle", S.low_re.best_circle), ("Purcell square", S.low_re.best_purcell_square))
#let beaten = families.filter(b => b.at(1).efficiency >= S.low_re.efficiency.efficiency)
#let unbeaten = families.filter(b => b.at(1).efficiency < S.low_re.efficiency.efficiency)
#let sci(x) = {
  let e = calc.floor(calc.log(x, base: 10) + 1e-9)
  let m = calc.round(x / calc.pow(10.0, e), digits: 2)
  if m == 1 { $10^(#e)$ } else { $#m times 10^(#e)$ }
}

// figures float to the top or bottom of a page, so a large one leaves no half-empty page
// captions come from the table of figures, which also drives their rules and report captions
#let FIGURES = yaml("/figures/figures.yaml")
#let fig(name, width: 100%) = figure(
  image("/results/figures/" + name + ".png", width: width),
  placement: auto,
  caption: {
    let entry = FIGURES.find(f => f.name == name)
    [#entry.title #text(size: 8pt, fill: gray.darken(30%))[(script #raw("figures/" + entry.at("script", default: name) + ".py"), config `config/config.yaml`)]]
  },
)

#align(center)[
  #text(size: 15pt, weight: "bold")[Connection vector fields and optimized coordinates for three-link swimmers at low and high Reynolds numbers: a reproduction]
  #v(0.4em)
  after R. L. Hatton and H. Choset @hatton2010connection · rebuilt end to end by the `swimgeom` workflow
]

#block(inset: (x: 1.5em))[
  *Abstract.* We rederive, from link velocity Jacobians and per-link drag or added-mass
  tensors, the local connection of Purcell's three-link swimmer in viscous (resistive force
  theory) and ideal (added mass) fluids, and rebuild the paper's connection vector fields,
  height functions, optimized coordinates and Purcell-stroke analysis. In optimized
  coordinates the body-velocity integral predicts the net displacement of Purcell strokes up
  to 1 rad within #pct(low.max_rel_error_bvi_optimized) (low Re) and
  #pct(high.max_rel_error_bvi_optimized) (high Re), against
  #pct(low.max_rel_error_bvi_original) and #pct(high.max_rel_error_bvi_original) in the
  original coordinates. The speed-optimal low-Re stroke, computed from the height functions and
checked by exact integration, #if beaten.len() == 0 [beats every circle and Purcell square.] else [beats
#if beaten.len() == 1 [every #unbeaten.at(0).at(0) but not the best] else [neither the best circle nor the best]
#beaten.at(-1).at(0) (amplitude #r(beaten.at(-1).at(1).amplitude, d: 2) rad), which the local search
misses.]
]

= The swimmers

The position $g = (x, y, theta) in S E(2)$ is the middle link's frame and the shape is
$r = (alpha_1, alpha_2)$, with link 1 (the tail) at $-alpha_1$ and link 3 (the head) at
$+alpha_2$ (@fig1). Each link has half-length $L$; the total length $6L$ is our unit of
length. The body velocity of link $i$ is $xi_i = J_i (r) mat(xi; dot(r))$, with $J_i$
derived symbolically from the link poses $g_i (r)$ as
$hat(xi)_i = g_i^(-1) hat(xi) g_i + g_i^(-1) dot(g)_i$.

*Low Reynolds number.* Resistive force theory gives each link the drag tensor
$T_i = "diag"(k L, r k L, r k L^3 slash 3)$ (paper eqs. 3–5, drag ratio $r = #low.parameters.drag_ratio$). The net
force on the swimmer is $F = sum_i J_i^T T_i J_i mat(xi; dot(r)) = Omega mat(xi; dot(r))$: the
force maps are the transposes of the velocity Jacobians. $F = 0$ gives
$ xi = -A(r) dot(r), quad A = Omega_(11)^(-1) Omega_(12). $

*High Reynolds number.* Each elliptical link ($a = L$, $b = L slash #high.parameters.aspect_ratio$) carries the added
mass $"diag"(rho pi b^2, rho pi a^2, M_theta)$ plus its own inertia at the fluid density
($m = rho pi a b$, $I = m (a^2 + b^2) slash 4$). The mass matrix
$MM = sum_i J_i^T (I_i + cal(M)_i) J_i$ has the structure of eq. 14, so $A = II^(-1) (II A)$
comes out of the same generic computation. Both regimes run through one code path
(per-link tensor $arrow.r sum J^T T J arrow.r A$); so do the kinematic snake ($r -> infinity$
without rotational drag) and the floating snake (no added mass).

#fig("fig1_model") <fig1>

= Connection vector fields

The rows of $-A$ are vector fields on the shape space, $xi_k = arrow(A)^k dot dot(r)$
(@fig2). As in the paper, both swimmers' fields look alike: both fluids resist lateral link
motion more than longitudinal motion.

#fig("fig2_connection_fields") <fig2>

= Height functions

By Stokes' theorem the net rotation over a stroke is the integral of $"curl" arrow(A)^theta$
over the enclosed area (@fig3); a clockwise loop around negative height gives a positive
displacement. For translation, the bracket term makes the total height function
$D A = "curl" arrow(A) + [arrow(A)_1, arrow(A)_2]$ only an estimate.

#fig("fig3_theta_height") <fig3>

= Optimized coordinates

The θ field is split by Hodge–Helmholtz on the
$plus.minus #r(low.grid_half_width, d: 2)$ rad square (#low.grid_points × #low.grid_points
bilinear finite elements, natural boundary conditions); the reference point is moved by a
coupled least-squares solve. The optimized frame is close to the centre of mass and the mean
link orientation, as the paper says: the RMS distance between the optimized reference point
and the centre of mass is #r(low.coordinates_check.rms_beta_xy_minus_centre_of_mass) body
lengths at low Re and #r(high.coordinates_check.rms_beta_xy_minus_centre_of_mass) at high Re
(the centre of mass itself is on average #r(low.coordinates_check.rms_centre_of_mass_offset)
from the middle link), and the RMS difference between $beta_theta$ and the mean orientation
$(alpha_2 - alpha_1) slash 3$ is #r(low.coordinates_check.rms_beta_theta_minus_mean_orientation)
and #r(high.coordinates_check.rms_beta_theta_minus_mean_orientation) rad, against an RMS mean
orientation of #r(low.coordinates_check.rms_mean_orientation) rad (@fig4, @fig5).

#fig("fig4_optimized_shapes") <fig4>
#fig("fig5_optimized_fields") <fig5>

= Purcell's stroke

Purcell's stroke @purcell1977life moves one joint at a time: clockwise squares $(a, a) -> (a, -a) -> (-a, -a) -> (-a, a)$ were integrated exactly on
$S E(2)$ (Magnus integrator, tolerance #sci(low.tolerance) body lengths). At low Re the forward
displacement peaks at $a = #r(low.peak_amplitude, d: 6)$ rad (#r(low.peak_dx, d: 6) body
lengths per cycle) and reverses sign at $a = #r(low.sign_reversal_amplitude, d: 6)$ rad, as
Becker et al. found @becker2003self; at high Re the peak is at
$a = #r(high.peak_amplitude, d: 6)$ rad (#r(high.peak_dx, d: 6) body lengths) and the reversal
at $a = #r(high.sign_reversal_amplitude, d: 6)$ rad. These are not read off the sampled curve
(whose best sample, at $a = #low.sampled_peak_amplitude$ and #high.sampled_peak_amplitude rad,
is a grid point): the peak is the root of $dif Delta x slash dif a$, which the variational
equations of the gait integration give with the exact $partial A slash partial alpha$, and the
reversal the root of $Delta x$, both by Brent's method on integrals converged to
#sci(low.exact_tolerance), and each amplitude is accurate to
#sci(calc.max(low.peak_amplitude_accuracy, low.sign_reversal_amplitude_accuracy, high.peak_amplitude_accuracy, high.sign_reversal_amplitude_accuracy)) rad
(measured: the change under a 100× tighter tolerance, plus the bracket). The optimized-coordinate
BVI has its own peak at $a = #r(low.bvi_optimized_peak_amplitude, d: 6)$ rad and zero at
$a = #r(low.bvi_optimized_zero_amplitude, d: 6)$ rad at low Re
(#r(high.bvi_optimized_peak_amplitude, d: 6) and #r(high.bvi_optimized_zero_amplitude, d: 6) rad at high Re).
For $a <= 1$ rad the BVI in
optimized coordinates is within #pct(low.max_rel_error_bvi_optimized) (low Re) and
#pct(high.max_rel_error_bvi_optimized) (high Re) of the true displacement; the Lie-bracket
estimate in original coordinates is within #pct(low.max_rel_error_cbvi_original) and
#pct(high.max_rel_error_cbvi_original), and the plain original-coordinate BVI is off by up to
#pct(low.max_rel_error_bvi_original) (@fig6).

#fig("fig6_purcell") <fig6>

= Optimal strokes

The paper explains Tam and Hosoi's low-Re optimum @tam2007optimal and Kanso's high-Re ellipses
@kanso2005locomotion with the height functions but computes no optimum; we do. Let $d = |(Delta x, Delta y)|$ be the net translation
per cycle: for a stroke without net rotation it does not depend on where on the loop the cycle
starts, while $Delta x$ and $Delta y$ in the start frame rotate with that phase. A stroke executed at constant metric speed has power $P = (S slash T)^2$ and speed
$U = d slash T$, where $S = integral.cont sqrt(dot(r)^T M dot(r)) dif t$ is the path length in
the dissipated-power (low Re) or kinetic-energy (high Re) metric $M$ from the derivation. At
fixed power $U = sqrt(P) d slash S$, and the towed-swimmer efficiency is $c_"tow" (d slash S)^2$,
so both are maximised by maximising $d slash S$. Strokes are Fourier series of order
#S.low_re.order\; $d$ is estimated by $Delta x$ from the optimized total height function, the
gradient is the Ramasamy–Hatton variational one @ramasamy2019geometry, and every optimum is re-integrated exactly on
$S E(2)$.

#let so = S.low_re
#let sh = S.high_re
At low Re the speed-optimal stroke reaches $d slash S = #r(so.efficiency.efficiency, d: 4)$
($d = #r(so.efficiency.distance, d: 4)$ body lengths per cycle, net rotation
#r(so.efficiency.dtheta, d: 6)) against #r(so.best_circle.efficiency, d: 4) for the best circle
(amplitude #r(so.best_circle.amplitude, d: 2) rad) and #r(so.best_purcell_square.efficiency, d: 4)
for the best Purcell square (#r(so.best_purcell_square.amplitude, d: 2) rad); the height-function
estimate was #r(so.efficiency.estimate.efficiency, d: 4). #if beaten.len() > 0 {
  let (name, best) = beaten.at(-1)
  let reach = so.efficiency.start_reach
  [The search is local, from circles and ellipses of at most #r(reach, d: 2) rad, and the best
  #name (#r(best.amplitude, d: 2) rad) #if best.amplitude > reach [lies beyond its reach] else [escapes it]#if best.amplitude > calc.pi / 2 [, in shapes where the outer links fold back over the
  middle one].]
} Its dimensionless efficiency is
#r(so.efficiency.dimensionless_efficiency, d: 4). #if so.efficiency.pinched [It is pinched at the
centre, like Tam and Hosoi's.] else [Unlike Tam and Hosoi's "peanut" it is convex, a rounded
oblong (@stroke-shapes asks why).]
Within joint limits $|alpha_i| <= #so.joint_limit$ rad, the stroke of largest displacement
($d = #r(so.max_displacement.distance, d: 4)$) #if so.max_displacement.crossed [crosses
itself: it runs clockwise round the well of negative x height and anticlockwise round the
corners where that height turns positive, so that both push it forwards] else if so.max_displacement.pinched [is pinched,
bending inwards where the x height function turns positive] else [is convex] (@fig7). At high Re
the optimum reaches $d slash S = #r(sh.efficiency.efficiency, d: 4)$ and the best ellipse
#r(sh.best_ellipse.efficiency, d: 4): Kanso's restriction to ellipses costs little. As the paper
says of Kanso's ellipses, our best ellipse is aligned with the well of the x height function:
its major axis lies at #r(sh.best_ellipse.principal_axes.tilt_deg, d: 0)° from the $alpha_1$
axis, along the diagonal well, though it is only mildly elongated (aspect ratio
#r(sh.best_ellipse.principal_axes.aspect, d: 2)): with the kinetic-energy path length as the
cost, a rounder, shorter path beats following the well to its ends (@fig8).

#fig("fig7_optimal_stroke") <fig7>
#fig("fig8_high_re_optimal", width: 62%) <fig8>

= Rotational added mass

With the potential-flow value $rho pi (a^2 - b^2)^2 slash 8$ instead of the printed
$rho (a^2 - b^2)^2$, the peak of $|"curl" arrow(A)^theta|$ changes from
#r(N.added_mass.max_abs_theta_height_paper) to
#r(N.added_mass.max_abs_theta_height_potential_flow) (largest pointwise difference
#r(N.added_mass.max_abs_difference)); the Purcell peak moves from #r(high.peak_dx, d: 4) to
#r(pf.peak_dx, d: 4) body lengths per cycle at $a = #r(pf.peak_amplitude, d: 6)$ rad (@fig9).

#fig("fig9_added_mass") <fig9>

= Hydrodynamic coupling at high Re

The paper names the coupled models as its future work. We solve them for the high-Re swimmer:
three ellipses of aspect ratio #cp.parameters.aspect_ratio in 2D potential flow, each of
semi-major axis $a = L (1 - g slash 2)$ with a gap $g = #cp.parameters.joint_gap L$ between
neighbouring tips in the straight shape, links at the fluid density. The coupled added mass
comes from a boundary-integral solution of the exterior Neumann problems: the trapezoidal rule
on each ellipse's parameter, the exact double-layer operator of an ellipse on itself, and the
shape derivatives of the linear system taken exactly (`hydrodynamics/coupled.md`). With
#tc.resolution_range.at(0) to #tc.resolution_range.at(1) nodes per ellipse,
chosen automatically for each shape from how close its links come, $A$ and $partial A$ agree
with the next resolution to #sci(tc.solver_accuracy) or better. The links may bend to
$plus.minus #r(tc.valid_half_width, d: 3)$ rad on both joints before they come closer than
the solver resolves; the grids use $plus.minus #r(tc.half_width, d: 3)$ rad, where no two
links come within half the gap. There the connection is tabulated on a
#tc.points_per_axis × #tc.points_per_axis Chebyshev grid whose interpolation error, measured
at random shapes against fresh solves, is #sci(tc.interpolation_error.A) on $A$. The
"decoupled" twin has the same ellipses, each with its isolated potential-flow added mass.

#let ce = N.strokes.high_re_coupled
#let de = N.strokes.high_re_decoupled
#if cp.peak_dx != none and dc.peak_dx != none and pf.peak_dx != none [
  Coupling raises the Purcell peak from #r(dc.peak_dx, d: 4) to #r(cp.peak_dx, d: 4) body
  lengths per cycle (#pct((cp.peak_dx - dc.peak_dx) / dc.peak_dx)) and moves it from
  $a = #r(dc.peak_amplitude, d: 3)$ to $#r(cp.peak_amplitude, d: 3)$ rad, while the gap alone
  changes it by only #pct((dc.peak_dx - pf.peak_dx) / pf.peak_dx) against the paper's geometry
  with the same added-mass model (@fig11).
] else [
  The sampled amplitudes do not bracket the Purcell peak of every model in this configuration
  (@fig11).
]
#if cp.sign_reversal_amplitude == none [No reversal occurs inside the grid#if pf.sign_reversal_amplitude != none [: the paper's reversal near
$a = #r(pf.sign_reversal_amplitude, d: 2)$ rad lies beyond the grid's $#r(tc.half_width, d: 2)$ rad,
close to the end of the valid shapes at $#r(tc.valid_half_width, d: 2)$ rad, where the head
and tail links of the C-shaped swimmer come within $0.01 a$ of each other].] else [The reversal
moves to $a = #r(cp.sign_reversal_amplitude, d: 3)$ rad.]
The most efficient coupled stroke moves
#if ce.efficiency.distance > de.efficiency.distance [further] else [less far],
$d = #r(ce.efficiency.distance, d: 4)$ against #r(de.efficiency.distance, d: 4) body lengths
per cycle, at #if ce.efficiency.efficiency < de.efficiency.efficiency [a lower] else [a higher]
$d slash S$, #r(ce.efficiency.efficiency, d: 4) against #r(de.efficiency.efficiency, d: 4)
(@fig12). What does not change is the picture: the x height function keeps its single diagonal
well, #if not ce.efficiency.pinched and not de.efficiency.pinched [the most efficient strokes
of both are convex loops along it,] the differences concentrate where the links come close, at
the corners of the shape space (@fig10), and within the joint limit $|alpha_i| <=
#ce.joint_limit$ rad the largest displacement per cycle goes from
#r(de.max_displacement.distance, d: 4) to #r(ce.max_displacement.distance, d: 4).

#fig("fig10_coupled_heights") <fig10>
#fig("fig11_coupled_purcell", width: 80%) <fig11>
#fig("fig12_coupled_strokes") <fig12>

= Hydrodynamic coupling at low Re <low-re-coupling>

#let lc = N.cases.low_re_coupled
#let ld = N.cases.low_re_decoupled
#let tl = N.tables.low_re_coupled
#let cl = N.strokes.low_re_coupled
#let dl = N.strokes.low_re_decoupled
At low Re the links become prolate spheroids of aspect ratio #lc.parameters.aspect_ratio,
again with semi-major axis $a = L (1 - g slash 2)$ and a gap $g = #lc.parameters.joint_gap L$,
their axes in the plane of motion, in unbounded 3D Stokes flow (2D Stokes flow has no bounded
solution). The coupled resistance comes from a spectral method: on each spheroid the flow is
a Papkovich–Neuber solution whose harmonics are the spheroid's own exterior spheroidal
harmonics, fitted to no slip by least squares; one spheroid alone reproduces Chwang and Wu's
exact resistances @chwang1975hydromechanics to rounding, and the shape derivatives are exact (complex-step
differentiation of the interactions, `hydrodynamics/coupled.md`). With harmonic degrees
#tl.resolution_range.at(0) to #tl.resolution_range.at(1), chosen for each shape from how
close its links come, $A$ and $partial A$ agree with the next resolution to
#sci(tl.solver_accuracy) or better; the #tl.points_per_axis × #tl.points_per_axis table on
$plus.minus #r(tl.half_width, d: 3)$ rad interpolates $A$ to #sci(tl.interpolation_error.A).
The decoupled twin gives each spheroid its exact isolated resistance: its drag ratio is
#r(tl.isolated_link.drag_ratio, d: 3), not resistive force theory's 2, and its rotational
drag is #r(tl.isolated_link.rotational_ratio, d: 3) times RFT's (transverse drag × $a^2 slash 3$).

#if lc.peak_amplitude != none and ld.peak_amplitude != none [
  The Purcell peak is #r(low.peak_dx, d: 4) body lengths per cycle with resistive force
  theory, #r(ld.peak_dx, d: 4) for the decoupled spheroids and #r(lc.peak_dx, d: 4) for the
  coupled ones (at $a = #r(low.peak_amplitude, d: 3)$, #r(ld.peak_amplitude, d: 3) and
  #r(lc.peak_amplitude, d: 3) rad): coupling changes the decoupled spheroids' peak by
  #pct((lc.peak_dx - ld.peak_dx) / ld.peak_dx) (@fig14).
] else [
  The sampled amplitudes do not bracket the Purcell peak of every model in this configuration
  (@fig14).
]
The most efficient coupled stroke reaches $d slash S = #r(cl.efficiency.efficiency, d: 4)$
($d = #r(cl.efficiency.distance, d: 4)$) against #r(dl.efficiency.efficiency, d: 4)
($d = #r(dl.efficiency.distance, d: 4)$) decoupled (@fig15); the height functions differ most
where the links come close (@fig13).

#fig("fig13_low_re_coupled_heights") <fig13>
#fig("fig14_low_re_coupled_purcell", width: 80%) <fig14>
#fig("fig15_low_re_coupled_strokes") <fig15>

*Slenderness.* As the spheroids get slender their drag ratio and rotational drag tend to
resistive force theory's, slowly, like $1 slash ln(a slash b)$; the Purcell peaks follow
(@fig16, @tab-slenderness; "–": no peak among the sampled amplitudes of the valid shapes).

#let dash(x) = if x == none [–] else [#r(x, d: 4)]
#float-table(
  [Slenderness: the spheroids' drag against resistive force theory's, and the Purcell peaks
  (RFT, $r = 2$: #r(low.peak_dx, d: 4)).],
  columns: 5,
  align: right,
  [$a slash b$], [drag ratio], [rotational drag / RFT's], [peak $Delta x$, decoupled], [peak $Delta x$, coupled],
  ..N.slenderness.map(row => (
    [#row.aspect_ratio], [#r(row.drag_ratio, d: 3)], [#r(row.rotational_ratio, d: 3)],
    dash(row.decoupled_peak_dx), dash(row.coupled_peak_dx),
  )).flatten(),
) <tab-slenderness>

#fig("fig16_slenderness") <fig16>

== What pinches a stroke <stroke-shapes>

Tam and Hosoi's speed-optimal stroke is pinched at the centre @tam2007optimal; ours is not.
Their model is Cox's slender-body theory to first order, valid where the links hardly push on
each other @raz2007comment, so hydrodynamic coupling is an unlikely cause. We ran the same
optimization (Fourier order #cl.order) on the paper's RFT model at drag ratios
#N.stroke_shapes.filter(c => c.parameters.hydrodynamics == "paper").map(c => c.parameters.drag_ratio).sorted().map(str).join(", "),
on the decoupled spheroids and on the coupled ones, and measured how much of its convex hull
each optimum leaves uncovered (@tab-hull; 0 for a convex loop; we call a loop pinched above
1 %).

#let shapes = N.stroke_shapes
#let model(c) = if c.parameters.hydrodynamics == "paper" [RFT, $r = #c.parameters.drag_ratio$] else [#c.parameters.hydrodynamics spheroids]
#float-table(
  [The share of its convex hull each optimal stroke leaves uncovered.],
  columns: 3,
  align: (left, right, right),
  [model], [max $d slash S$], [max $Delta x$, $|alpha_i| <= #cl.joint_limit$ rad],
  ..shapes.map(c => (model(c), ..(c.efficiency, c.max_displacement).map(o => [#pct(o.hull_deficit)#if o.crossed [, crossed]]))).flatten(),
) <tab-hull>
#let pinched_speed = shapes.filter(c => c.efficiency.pinched)
#let pinched_limit = shapes.filter(c => c.max_displacement.pinched)
#let crossed = shapes.filter(c => c.efficiency.crossed or c.max_displacement.crossed)
#let which = if crossed.len() == shapes.len() [here, in every model] else [#crossed.map(c => model(c)).join(", ")]
#if crossed.len() > 0 [
  A crossed stroke (#which) encloses shapes in both senses,
  like a figure eight: it runs clockwise round negative x height and anticlockwise round
  positive, so both regions push it forwards; its hull deficit counts what it encloses in
  either sense. ]
#if pinched_speed.len() == 0 [
  In none of these models is the speed-optimal stroke pinched: neither coupling nor the drag
  coefficients (drag ratio, the spheroids' rotational drag) make it so. ] else [
  The speed-optimal stroke is pinched for
  #pinched_speed.map(c => model(c)).join(", ") and convex for the others. ]
#if pinched_limit.len() > 0 [
  The stroke of largest displacement within the joint limit is pinched for
  #pinched_limit.map(c => model(c)).join(", "): there the limit binds, and the stroke
  bends inwards between the corners of the allowed square. ] else if shapes.all(c => not c.max_displacement.crossed) [
  The stroke of largest displacement within the joint limit is convex too at this Fourier
  order, with at most #pct(calc.max(..shapes.map(c => c.max_displacement.hull_deficit))) of
  its hull uncovered. ]
We have not rebuilt Tam and Hosoi's own computation; what these models show is in
@tab-hull and @fig17.

#fig("fig17_stroke_shapes") <fig17>

== Design: the link-length ratio <design>

The paper's swimmer has three equal links. With outer links $lambda$ times the middle one
($lambda = ell_1 slash ell_2 = ell_3 slash ell_2$, total length fixed at one body length) the
derivation stays closed form, with $lambda$ one more symbol. The design study
"#N.study.name" evaluates #N.study.points designs of the RFT swimmer over $lambda$ and the
drag ratio $r$ (@fig18): the Purcell square's peak displacement, the most efficient stroke's
$d slash S$ and the largest $Delta x$ of a stroke within $|alpha_i| <= #N.study.settings.joint_limit$ rad
(Fourier order #N.study.settings.stroke_order). For each $r$ the best $lambda$ is the vertex of
the parabola in $ln lambda$ through the best sample and its neighbours; "±" is its distance
to the maximum of the cubic through four samples, our measure of how well the grid locates
it. The gain is over equal links ($lambda = 1$); @tab-design lists both.

#let opt(r, q) = N.study.optima.find(o => o.drag_ratio == r and o.quantity == q)
#let at(o) = if o.argmax == none [#o.sampled_argmax (sampled)] else [#r(o.argmax, d: 2) ± #pct(o.relative_accuracy)]
#let gain(o) = if o.gain_over_default == none [–] else [+#pct(o.gain_over_default)]
#let ratios = N.study.optima.map(o => o.drag_ratio).dedup()
#let Q = ("purcell_peak_dx", "efficient_stroke_d_over_s", "max_displacement_distance")
#float-table(
  [The best link-length ratio $lambda$ at each drag ratio, and its gain over equal links.],
  columns: 7,
  align: right,
  [$r$], [best $lambda$: Purcell peak], [gain], [best $lambda$: $d slash S$], [gain], [best $lambda$: max-$Delta x$ stroke's $d$], [gain],
  ..ratios.map(x => (([#x],) + Q.map(q => (at(opt(x, q)), gain(opt(x, q)))).flatten())).flatten(),
) <tab-design>
#let p2 = N.study.optima.find(o => o.quantity == "purcell_peak_dx" and o.drag_ratio == 2.0)
#let m2 = N.study.optima.find(o => o.quantity == "max_displacement_distance" and o.drag_ratio == 2.0)
#let best(o) = if o.argmax == none { o.sampled_argmax } else { o.argmax }
#let falling(q) = {
  let xs = ratios.map(x => best(opt(x, q)))
  range(xs.len() - 1).all(i => xs.at(i + 1) <= xs.at(i))
}
#let names = (
  purcell_peak_dx: [the Purcell peak],
  efficient_stroke_d_over_s: [$d slash S$],
  max_displacement_distance: [the joint-limited stroke's $d$],
)
#let falls = Q.filter(q => falling(q))
#let others = Q.filter(q => not falling(q))
#if N.study.optima.all(o => best(o) > 1) [
  Outer links longer than the middle one pay: every optimum lies at $lambda > 1$. ] else [
  The optimum is not always at $lambda > 1$ (table). ]
#if falls.len() > 0 [
  The best $lambda$ for #falls.map(q => names.at(q)).join(", ", last: " and ") moves towards
  equal links as the drag ratio grows#if others.len() > 0 [; that for
  #others.map(q => names.at(q)).join(", ", last: " and ") does not move monotonically].
]
#if p2 != none and m2 != none [
  At the paper's $r = 2$ the best design moves #gain(p2) farther per Purcell square and
  #gain(m2) farther per stroke within the joint limit than equal links. ]
The joint-limited stroke is the best a multi-start local search finds for the height-function
estimate of $Delta x$, from circles, ellipses and loops round the regions where the x height
function has one sign; the best six are integrated exactly and the largest net translation per
cycle $d$ is kept. A stroke may cross itself (a figure eight, clockwise round negative height
and anticlockwise round positive) but encloses no shape twice. We report $d$ rather than
$Delta x$: for strokes of nearly equal $d$ the direction of the net translation, and with it
$Delta x$, turns by several degrees with where the cycle starts, while $d$ does not.
Giraldi, Martinon and Zoppello report roughly 60 % more displacement than the classical
design @giraldi2015optimal. The setups differ: they optimize the stroke together with the
design, from an asymptotic estimate for small strokes, while each of our quantities fixes its
stroke family. We fix the total length and report displacement in body lengths, so a design
is not credited for being longer; whether their comparison does the same we could not check. Becker, Koehler and Stone also discuss the arm-to-body ratio for
Purcell's stroke @becker2003self. We could not check their figure against a copy of the
paper, so we do not quote it.

#fig("fig18_design_study") <fig18>

// every figure and table before the errata and references, not after them
#place.flush()

= Errata

- Eq. 6: the terms printed as $L dot(xi)_theta$ are $L xi_theta$ (a velocity, not an
  acceleration).
- Eq. 9: the moment row of the force map of link 1 is $[+L sin alpha_1, -L (1 + cos alpha_1), 1]$,
  the transpose of the velocity Jacobian of eq. 6; the printed first entry has the wrong sign.
  We derive every force map as $J_i^T$ rather than copying printed matrices.
- Eq. 15: the rotational added mass of an ellipse in potential flow is
  $rho pi (a^2 - b^2)^2 slash 8$; the printed $rho (a^2 - b^2)^2$ lacks the factor $pi slash 8$.
  The paper's results used the printed value, which we keep by default.

= Reproduction

Everything above was produced by `snakemake --cores all` from a clean clone: the derivation
(SymPy, cached), C code generation, coordinate optimization, the Purcell sweep, the figures
and this document. `results/MANIFEST.sha256` lists checksums of every figure, table, the
generated code, the FMUs and this PDF.

#bibliography("references.bib", title: "References", style: "ieee")
