- name: Articles
  href: ../docs/
- name: API reference
  href: api/
