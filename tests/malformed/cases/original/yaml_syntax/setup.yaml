box_object:
  shape: [1, 1
  contact_file: x
