%YAML:1.0
---
cameras: [ {{ name: ]] left
  K: !!opencv-matrix rows 3 :: 
