%YAML:1.0
---
version: 1
units: m
calibration: weak
cameras:
   -
      name: left
      image_width: 800
      image_height: 800
   -
      name: right
      image_width: 800
      image_height: 800
F: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1.0e-05, -6.8418224783687345e-06, -1.2510434883071101e-03,
       -6.8418224783687345e-06, -2.8674056969437909e-22,
       2.2910772730607220e-02, -1.2510434883071101e-03,
       -1.7444156570390602e-02, 9.9958374715738252e-01 ]
