%YAML:1.0
---
cameras:
   -
      K: !!opencv-matrix
         rows: 3
         : d
