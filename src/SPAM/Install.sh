# Install/uninstall the SPAM package files in LAMMPS's src/ (legacy make: make yes-spam)
# mode = 0/1/2 for uninstall/install/update; SPAM needs the SPH package (atom_style sph)

mode=$1

# enforce using portable C locale
LC_ALL=C
export LC_ALL

# arg1 = file, arg2 = file it depends on

action () {
  if (test $mode = 0) then
    rm -f ../$1
  elif (! cmp -s $1 ../$1) then
    if (test -z "$2" || test -e ../$2) then
      cp $1 ..
      if (test $mode = 2) then
        echo "  updating src/$1"
      fi
    fi
  elif (test -n "$2") then
    if (test ! -e ../$2) then
      rm -f ../$1
    fi
  fi
}

if (test $mode = 1) && (test ! -e ../atom_vec_sph.h) then
  echo "Must install the SPH package with SPAM (make yes-sph)"
  exit 1
fi

for file in *.cpp *.h; do
  action $file atom_vec_sph.h
done
