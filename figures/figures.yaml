# The figures: one entry each drives its Snakemake rule (figures/rules.smk), its caption in
# the HTML report (captions/figure.rst) and its caption in the paper (paper/paper.typ).
# name: the rule; script: figures/<script>.py that draws it (default: the name); title: the
# paper's caption; caption: the report's. Inputs are in figures/rules.smk (they depend on the
# configured cases).
- name: fig1_model
  title: The model and its coordinates.
  caption: 'The three-link swimmer: links, joint angles α₁, α₂ (link 1 at −α₁, link 3 at +α₂), the middle-link body frame and the body velocity ξ = −A(r)ṙ.'
- name: fig2_connection_fields
  title: Connection vector fields in the original coordinates.
  caption: Connection vector fields A⃗ˣ, A⃗ʸ, A⃗ᶿ (rows of −A) of the low- and high-Re swimmers in the original coordinates (paper Fig. 2).
- name: fig3_theta_height
  title: θ height functions.
  caption: θ height functions curl A⃗ᶿ of the low- and high-Re swimmers (paper Fig. 3).
- name: fig4_optimized_shapes
  title: The swimmer in original and optimized coordinates.
  caption: The swimmer at the configured shapes (``figures.shapes``; five by default) with θ = 0 in the original and in the optimized coordinates (paper Fig. 4).
- name: fig5_optimized_fields
  title: Fields and height functions in optimized coordinates.
  caption: Connection vector fields and height functions in optimized coordinates, both regimes (paper Fig. 5).
- name: fig6_purcell
  title: Purcell strokes and the resulting displacements.
  caption: '(a) Purcell squares on the optimized x height function; (b, c) net displacement against amplitude: true, BVI in optimized coordinates, Lie-bracket estimate in original coordinates, with the exact peak (star) and sign reversal (circle) found by root-finding (paper Fig. 6).'
- name: fig7_optimal_stroke
  title: Optimal low-Re strokes.
  caption: 'Optimal low-Re strokes (speed-optimal and maximum displacement within joint limits) on the optimized A⃗ˣ field and on the x height-function contours (paper Fig. 7). d/S: the exact net translation per cycle d (the length of (Δx, Δy)) over the metric path length S.'
- name: fig8_high_re_optimal
  title: High-Re optimal stroke and best ellipse.
  caption: 'High-Re optimal stroke and best ellipse (Kanso''s family) on the optimized x height function (paper §6.3). d/S: the exact net translation per cycle d (the length of (Δx, Δy)) over the kinetic-energy path length S.'
- name: fig9_added_mass
  title: Printed versus potential-flow rotational added mass.
  caption: The high-Re θ height function with the paper's printed rotational added mass ρ(a²−b²)² and with the potential-flow value ρπ(a²−b²)²/8, and their difference (not in the paper).
- name: fig10_coupled_heights
  script: coupled_heights
  title: Height functions, decoupled versus coupled ellipses.
  caption: 'The x and θ height functions in optimized coordinates of the high-Re swimmer of three ellipses (a/b = 10, joint gap 0.1 L): each link alone (decoupled) and coupled through the 2D potential flow round all three, with their difference (beyond the paper; model in ``hydrodynamics/coupled.md``).'
- name: fig11_coupled_purcell
  script: coupled_purcell
  title: 'Purcell sweep: coupling and geometry.'
  caption: Net displacement per Purcell square against its amplitude for the paper's high-Re model, its potential-flow variant, the decoupled ellipses with joint gaps and the coupled swimmer; stars mark the exact peaks, circles the exact reversals, the dotted line the end of the coupled model's grid domain (beyond the paper).
- name: fig12_coupled_strokes
  script: coupled_strokes
  title: Most efficient strokes, decoupled and coupled.
  caption: The most efficient strokes (maximum d/S, Fourier order from the configuration) of the decoupled and coupled high-Re swimmers, each drawn on its own x height function with the other's optimum for comparison (beyond the paper).
- name: fig13_low_re_coupled_heights
  script: coupled_heights
  title: Height functions, decoupled versus coupled spheroids.
  caption: 'The x and θ height functions in optimized coordinates of the low-Re swimmer of three prolate spheroids (a/b = 20, joint gap 0.1 L) in 3D Stokes flow: each link alone with its exact (Chwang–Wu) resistance (decoupled) and coupled through the flow round all three, with their difference (beyond the paper; model in ``hydrodynamics/coupled.md``).'
- name: fig14_low_re_coupled_purcell
  script: coupled_purcell
  title: 'Purcell sweep at low Re: RFT, decoupled and coupled spheroids.'
  caption: Net displacement per Purcell square against its amplitude for the paper's RFT model, the decoupled spheroids with joint gaps and the coupled spheroids in 3D Stokes flow; stars mark the exact peaks, circles the exact reversals, the dotted line the end of the coupled model's grid domain (beyond the paper).
- name: fig15_low_re_coupled_strokes
  script: coupled_strokes
  title: Most efficient low-Re strokes, decoupled and coupled spheroids.
  caption: The most efficient strokes (maximum d/S, d/S with the power metric, Fourier order from the configuration) of the decoupled and coupled spheroid swimmers at low Re, each drawn on its own x height function with the other's optimum for comparison (beyond the paper).
- name: fig16_slenderness
  title: 'Slenderness: from spheroids to resistive force theory.'
  caption: '(a) The isolated spheroid''s exact drag ratio (transverse/axial) and rotational drag relative to RFT''s (transverse drag × a²/3) against its aspect ratio, with the RFT values; (b) the Purcell sweep''s peak displacement, decoupled and coupled spheroids, against the aspect ratio, with the paper''s RFT peak (beyond the paper).'
- name: fig17_stroke_shapes
  title: 'What pinches a low-Re stroke: drag models and objectives.'
  caption: '(a) The speed-optimal strokes (maximum d/S) of the paper''s RFT model at several drag ratios and of the decoupled and coupled spheroids in Stokes flow; (b) the strokes of largest displacement within the joint limit of the same models. The hull deficit is the share of a loop''s convex hull that it leaves uncovered: 0 for a convex loop. A crossed stroke encloses shapes in both senses, like a figure eight (beyond the paper).'
- name: fig18_design_study
  script: study_maps
  title: 'Design study: link-length ratio and drag ratio.'
  caption: 'The paper''s low-Re (RFT) swimmer with outer links λ times the middle one at fixed total length: top, each quantity over λ and the drag ratio r, with the optimum λ for each r (stars); bottom, the same against λ, one line per r. The dotted line is the paper''s equal links (beyond the paper; table in ``results/studies/``).'
