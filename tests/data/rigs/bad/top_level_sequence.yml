%YAML:1.0
---
# a top-level sequence, which OpenCV 4.6 parses forever
 - 0
x  -
