object: : box
