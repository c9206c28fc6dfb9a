# The last section of the report: the paper beside flexarm, and why they differ. The words live
# here; python/flexarm/report/paper.py computes the numbers (from the studies' study.json and
# scenarios/paper_values.yaml) and fills the {placeholders} (Python format specs; a figure that was
# not measured shows as a dash).
name: paper_comparison
title: Where flexarm and the paper differ, and why
text: >-
  Every number of the paper stands beside flexarm's in the tables above. Where they differ, this
  section sets out what flexarm computes about the difference: its modal analysis, its shaper
  designs and runs made for the purpose (studies 9 to 11). The model is not tuned to the paper
  anywhere; its checks are the exact solutions, conservation laws and independent formulations of
  the tests (docs/model.md).

frequencies:
  title: The first closed-loop frequency against the paper's Table 1
  columns: ["payload [g]", point, "flexarm [Hz]", "paper [Hz]", paper / flexarm, "paper / 2 [Hz]",
            "flexarm vs paper / 2 [%]"]
  note: >-
    The paper's frequencies are {lowest:.3g} to {highest:.3g} times flexarm's, at every point and
    payload. flexarm's first mode is checked independently: each link's clamped–free frequencies
    against the Euler–Bernoulli closed form, and the whole arm's equations against a literal
    transcription of the paper's DeNOC matrices (tests/model, tests/dynamics). Were the paper's
    values ω/π, twice the frequency in Hz, quoted as Hz, their halves would agree with flexarm's
    without payload to within {unloaded:.2g} % at every point;{loaded} the payloads part because
    the paper's frequencies fall too little with the payload (the payload trend below). That
    reading fits the unloaded frequencies, the deflections and the delay best.
  # One for each payload above zero, appended to the note's list.
  loaded: " with {payload:.3g} g to within {largest:.2g} %;"
  missing: The frequency study did not run (flexarm reproduce --only).

delay:
  title: The paper's time delay is two ZVDD lengths
  columns: [quantity, "[s]"]
  rows:
    - "ZVDD length at the paper's P1, {p1:.5g} Hz, ζ {damping:.3g} (1.5 damped periods)"
    - "ZVDD length at the paper's P3, {p3:.5g} Hz, ζ {damping:.3g}"
    - their sum
    - the paper's "time delay"
    - added motion time of the paper's procedure on flexarm's arm (study 9)
    - added motion time of flexarm's tuned ZVDD, overlapped (study 2)
  note: >-
    To four digits the paper's delay is the sum of two ZVDD lengths at its own P1 and P3
    frequencies ({first:.4g} + {second:.4g} = {total:.4g} s): its shaper was designed for Table 1's
    frequencies, the arc and the line shaped one after the other. flexarm's sequential scheme with
    those frequencies (study 9) ends the motion {reproduced:.4g} s later. A ZVDD tuned to flexarm's
    arm at P1 is {tuned_length:.3g} s long, 1.5 periods of its {tuned_frequency:.4g} Hz mode:
    nearly twice the paper's shaper for P1.

convexity:
  title: "The payload trend: R = [1/f²(100 g) − 1/f²(0)] / [1/f²(25 g) − 1/f²(0)]"
  columns: [point, flexarm, paper]
  note: >-
    A payload that only adds mass at the tip makes 1/f₁² convex in its mass m: ω₁²(m) is the least
    of the Rayleigh quotients xᵀKx / xᵀ(M₀ + m M_p)x, so 1/ω₁² is the largest of functions affine in
    m. For 0, 25 and 100 g convexity gives R ≥ 4. flexarm's R is {smallest_ours:.3g} or more; the
    paper's is at most {largest_paper:.3g}. No arm that carries its payload as a tip mass can give
    Table 1's payload trend, whatever its stiffness: the paper's frequencies fall too little from
    25 to 100 g. This difference flexarm cannot explain.

arms:
  title: Arms that vibrate at the paper's frequencies (study 10)
  columns: [arm, "first mode at P1 [Hz]", "peak u₁(L₁), unshaped [mm]", "peak u₁(L₁), ZVDD [mm]",
            "the paper's [mm]"]
  # label: (unshaped run, ZVDD run)
  rows:
    - ["the stated arm (2 mm strip, 210 GPa)", semicircle/flexible, semicircle/flexible_zvdd]
    - ["E × 4.3738 (f₁ at P1 = the paper's 3.6139 Hz)", calibrated/calibrated,
       calibrated/calibrated_zvdd]
    - [a 4 mm strip, calibrated/strip_4mm, calibrated/strip_4mm_zvdd]
  papers: "{unshaped:.4g} → {shaped:.4g}"
  note: >-
    An arm stiff enough to have the paper's first frequency deflects {calibrated:.3g} mm on the
    paper's task, not the paper's {papers:.4g} mm; flexarm's stated arm deflects {stated:.4g} mm,
    {more:.2g} % more than the paper's. The paper's deflections belong to an arm about as soft as
    the one it states, whose first mode is near 1.8 Hz, which is what the ω/π reading of its
    frequencies says too.

shaping:
  title: Shaping and the error to the path, on the arc (studies 2, 9 and 11)
  columns: [command, "tip to the path [mm]", "tip to the command [mm]",
            "the command's own distance from the path [mm]", "residual tip motion [mm]",
            "added motion time [s]"]
  rows:
    - [unshaped, semicircle/flexible]
    - ["flexarm's tuned ZVDD, joint space", semicircle/flexible_zvdd]
    - ["the paper's ZVDD, joint space", paper_shaper/papers_zvdd]
    - ["flexarm's tuned ZVDD, path space", path_shaping/semicircle_path]
  note: >-
    Convolving the hub-angle command with the tuned ZVDD (about 0.7 s long) averages configurations
    up to 0.7 s apart, and the command's own rigid tip cuts {cut:.3g} mm inside the arc. The tip
    follows that command better than the unshaped one (its error to the command falls from
    {unshaped:.3g} to {shaped:.3g} mm, by {fall:.2g} %), but the command is off the path. The
    paper's shorter shaper cuts only {paper_cut:.2g} mm, which is why its error to the path falls;
    it leaves {paper_residual:.3g} mm of residual motion against the tuned shaper's
    {tuned_residual:.3g} mm. Shaping the path's timing instead (shaper.space: path) keeps the
    command on the path.

open:
  title: What flexarm cannot explain
  columns: [figure, the paper's, flexarm's, why it is left open]
  trend: [the payload trend R at P1, "≥ 4 (convexity)",
          "no tip mass on any arm gives R < 4; the paper does not say how its frequencies were
          computed"]
  repeated: ["shaped peak u₂(L₂) at 25 g [mm]",
             "the paper's four digits repeat its 0 g value ({repeated:.4g}): a transcription, most
             likely"]
  peak: ["unshaped peak u₁(L₁) at 0 g [mm]",
         "the unloaded frequencies agree under the ω/π reading, the deflections only to
         {difference:.2g} %; the paper gives neither its integrator, its tolerances nor any
         structural damping"]
  words:
    - [the tracking error, "“between desired and obtained trajectory”",
       set beside the tip's distance to the path,
       "not defined in the paper; the distance to the path is the reading under which a shaper
       with a delay can lower it"]
    - [the B-splines' control points, in a figure only, "study 5's own (docs/studies.md)",
       "no numbers given, so study 5 cannot be the paper's paths"]
