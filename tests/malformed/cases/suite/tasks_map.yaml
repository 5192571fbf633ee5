tasks: {task: task.yaml}
