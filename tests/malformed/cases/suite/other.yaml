seeds: 1
tasks: [{task: task.yaml, name: included}]
