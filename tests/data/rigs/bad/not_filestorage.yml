cameras:
  - name: left
