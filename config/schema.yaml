$schema: "https://json-schema.org/draft/2020-12/schema"
description: wingstore pipeline configuration (each study is checked again, point by point, by wingstore.study.Study)
type: object
properties:
  chunk_size:
    type: integer
    minimum: 1
    default: 50
    description: sweep points per solve job
  studies:
    type: object
    description: study name -> {analysis, base, axes, options}
    # reports/table1.md (rule table1, needed by rule all and the report) reads these two
    required: [table1_goland, table1_stand_in]
    propertyNames:
      pattern: "^[^/]+$"
      description: a study name holds no "/" (it names the file results/<study>.nc)
    additionalProperties:
      type: object
      properties:
        analysis:
          enum: [modes, static, divergence, flutter, vg]
        base:
          type: object
        axes:
          type: object
        options:
          type: object
        chunk_size:
          type: integer
          minimum: 1
          description: sweep points per solve job of this study (default the top-level chunk_size)
      required: [analysis, base]
      additionalProperties: false
  figures:
    type: object
    description: figure id (a key of wingstore.figures.FIGURES) -> {caption}
    additionalProperties:
      type: object
      properties:
        caption:
          type: string
      required: [caption]
      additionalProperties: false
    default: {}
required: [studies]
additionalProperties: false
