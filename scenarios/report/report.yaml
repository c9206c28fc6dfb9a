# The report's own words (python/flexarm/report renders report.md and report.html from the studies'
# study.json with them): its title and the paragraph before the studies.
title: "flexarm: the paper's studies, reproduced"
html_subject: >-
  Command shaped trajectory tracking of a two-link flexible manipulator: every study of
  `flexarm reproduce`, its tables and figures.
intro: >-
  Produced by `flexarm reproduce`. Every figure below is measured from the simulations in the
  folders named; the scenario files are in scenarios/ and the study manifests in
  scenarios/studies/.
