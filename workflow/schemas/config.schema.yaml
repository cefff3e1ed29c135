$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  camless configuration. Each strand's section lives in its own file next to this one
  (inlined by camless.config.load_schema). Every key is required and no other keys are
  allowed, so that a typo stops the run before any job.
type: object
additionalProperties: false
required: [actuator, engine, volterra, identification, imaging, control]
properties:
  actuator:
    $ref: actuator.schema.yaml
  engine:
    $ref: engine.schema.yaml
  volterra:
    $ref: volterra.schema.yaml
  imaging:
    $ref: imaging.schema.yaml
  identification:
    $ref: identification.schema.yaml
  control:
    $ref: control.schema.yaml
