vehicle:
  hull:
    surfaces:
      - {area: 1.0, span: 1.2, position: [0, 0]}
