# Every task of the project's own suites: the environment-contact tasks and the in-hand protocol.
include: [other.yaml]
