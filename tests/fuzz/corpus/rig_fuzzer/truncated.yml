%YAML:1.0
---
version: 1
units: m
calibration: metric
cameras:
   -
      name: left
      image_width: 800
      image_height: 800
      K: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 1600., 0., 3.9950000000000000e+02, 0., 1600.,
             3.9950000000000000e+02, 0., 0., 1. ]
      dist: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ 0., 0., 0., 0., 0. ]
      R: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 8.660254037844387