include: other.yaml
