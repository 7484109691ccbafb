%YAML:1.0
---
# an indented top level, which OpenCV 4.6 parses forever
 t:0
- --
