# make docs: the pages under docs/, with the config reference and the results page made first
# (from the schema, and from results/ by `yielding report`), built warning-free into site/.
site_name: yielding
site_description: Thermal rounding of the yielding transition, reproduced end to end
docs_dir: docs
site_dir: site
theme:
  name: material
markdown_extensions:
  - tables
  # $...$ and $$...$$ to MathML at build time (latex2mathml): browsers draw it with no script
  # and no download, so the equations render offline.
  - l2m4m:LaTeX2MathMLExtension
  - toc:
      permalink: true
nav:
  - Home: index.md
  - Models and scenes: models.md
  - Config reference: config.md
  - Statistics and reproducibility: statistics.md
  - Fits and analyses: analysis.md
  - Results of the run: results.md
  - Accuracy, cost and speed: measurements.md
  - Running on a cluster: cluster.md
  - Layout and development: development.md
