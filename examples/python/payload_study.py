"""An example of flexarm from Python: the paper's semicircle with three payloads, shaped and not,
run in memory, with the peak deflection and the residual vibration of each.

    PYTHONPATH=P/lib/python3/dist-packages /usr/bin/python3 examples/python/payload_study.py
"""

import os

import flexarm as fa

scenarios = os.path.join(fa.data_dir(), "scenarios")
for shaper in ("none", "zvdd"):
    for payload in (0.0, 0.025, 0.1):
        result = fa.run(os.path.join(scenarios, "semicircle_flexible.yaml"),
                        {"arm.payload.mass": payload, "shaper.type": shaper})
        summary = result.summary
        print(f"{shaper:>5} {1e3 * payload:5.0f} g: peak deflection of link 1 "
              f"{1e3 * summary['max_abs_tip_deflection'][0]:6.2f} mm, residual tip motion "
              f"{1e3 * summary['residual']['max_tip_distance']:6.2f} mm")
