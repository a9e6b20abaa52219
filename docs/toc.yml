- name: Model
  href: model.md
- name: Reliability
  href: reliability.md
- name: Style parameters
  href: parameters.md
- name: Public API
  href: api.md
- name: Integration
  href: integration.md
- name: Engines
  href: engines.md
- name: Scene format
  href: scene-format.md
- name: Snapshot format
  href: snapshot-format.md
- name: Performance
  href: performance.md
- name: Benchmarks
  href: ../benchmarks/README.md
- name: Figures
  href: figures.md
