tasks: [task.yaml]
