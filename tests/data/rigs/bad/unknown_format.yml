%YAML:1.0
---
focal: 1600
baseline: 0.3
